# expect: tests/gaits/bad/shape_not_map.yaml:3:8: error: 'shape' must be a map from the shape variables .alpha1, alpha2. to their series, not a list
gait: fourier
shape: [0.6, 0.6]
