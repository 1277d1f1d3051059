# expect: tests/gaits/bad/missing_gait.yaml:2:1: error: missing required key 'gait' in the gait file
shape:
  alpha1: {sin: [0.6]}
  alpha2: {cos: [0.6]}
