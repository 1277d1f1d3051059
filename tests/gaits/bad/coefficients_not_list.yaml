# expect: tests/gaits/bad/coefficients_not_list.yaml:5:17: error: cos of 'alpha2' must be a list of numbers, not a scalar
gait: fourier
shape:
  alpha1: {sin: [0.6]}
  alpha2: {cos: 0.6}
