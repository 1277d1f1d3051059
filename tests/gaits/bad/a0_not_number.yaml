# expect: tests/gaits/bad/a0_not_number.yaml:4:16: error: a0 of 'alpha1' must be a number, not a list
gait: fourier
shape:
  alpha1: {a0: [0], sin: [0.6]}
  alpha2: {cos: [0.6]}
