# expect: tests/gaits/bad/coefficient_not_number.yaml:4:23: error: sin.1. of 'alpha1' must be a number, got 'abc'
gait: fourier
shape:
  alpha1: {sin: [0.6, abc]}
  alpha2: {cos: [0.6]}
