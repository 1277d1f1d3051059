# expect: tests/gaits/bad/coefficient_overflow.yaml:4:18: error: sin.0. of 'alpha1' is out of range for a double, got '1e999'
gait: fourier
shape:
  alpha1: {sin: [1e999]}
  alpha2: {cos: [0.6]}
