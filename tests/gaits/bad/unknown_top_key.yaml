# expect: tests/gaits/bad/unknown_top_key.yaml:3:1: error: unknown key 'period' in the gait file. expected one of: gait, shape
gait: fourier
period: 6.28
shape:
  alpha1: {sin: [0.6]}
  alpha2: {cos: [0.6]}
