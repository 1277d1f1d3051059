# expect: tests/gaits/bad/coefficient_expression.yaml:5:18: error: cos.0. of 'alpha2' must be a number, got 'pi/4'
gait: fourier
shape:
  alpha1: {sin: [0.6]}
  alpha2: {cos: [pi/4]}
