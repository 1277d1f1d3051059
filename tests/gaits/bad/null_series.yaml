# expect: tests/gaits/bad/null_series.yaml:4:3: error: the series of 'alpha1' must be a map with keys a0, cos and sin, not null
gait: fourier
shape:
  alpha1:
  alpha2: {cos: [0.6]}
