# expect: tests/gaits/bad/duplicate_key.yaml:3:1: error: duplicate key 'gait' in the gait file .first at line 2.
gait: fourier
gait: expression
shape:
  alpha1: {sin: [0.6]}
  alpha2: {cos: [0.6]}
