# expect: tests/gaits/bad/unknown_shape_variable.yaml:6:3: error: unknown shape variable 'alpha3'. the model's shape variables are: alpha1, alpha2
gait: fourier
shape:
  alpha1: {sin: [0.6]}
  alpha2: {cos: [0.6]}
  alpha3: {cos: [0.6]}
