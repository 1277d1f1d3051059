# expect: tests/gaits/bad/unknown_gait_type.yaml:2:7: error: unknown gait type 'spline'. expected one of: fourier, expression
gait: spline
shape:
  alpha1: {sin: [0.6]}
  alpha2: {cos: [0.6]}
