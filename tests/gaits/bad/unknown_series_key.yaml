# expect: tests/gaits/bad/unknown_series_key.yaml:5:21: error: unknown key 'cosine' in the series of 'alpha2'. expected one of: a0, cos, sin
gait: fourier
shape:
  alpha1: {sin: [0.6]}
  alpha2: {a0: 0.1, cosine: [0.6]}
