# expect: tests/gaits/bad/missing_shape_variable.yaml:4:3: error: missing shape variable 'alpha2' in 'shape'
gait: fourier
shape:
  alpha1: {sin: [0.6]}
