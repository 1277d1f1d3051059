# expect: tests/gaits/bad/series_not_map.yaml:4:11: error: the series of 'alpha1' must be a map with keys a0, cos and sin, not a list
gait: fourier
shape:
  alpha1: [0.6]
  alpha2: {cos: [0.6]}
