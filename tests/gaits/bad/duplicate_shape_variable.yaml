# expect: tests/gaits/bad/duplicate_shape_variable.yaml:5:3: error: duplicate key 'alpha1' in 'shape' .first at line 4.
gait: fourier
shape:
  alpha1: {sin: [0.6]}
  alpha1: {cos: [0.6]}
  alpha2: {cos: [0.6]}
