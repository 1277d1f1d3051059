# expect: tests/gaits/bad/coefficient_quoted.yaml:4:18: error: sin.0. of 'alpha1' must be a number, not the string '0.6'
gait: fourier
shape:
  alpha1: {sin: ["0.6"]}
  alpha2: {cos: [0.6]}
