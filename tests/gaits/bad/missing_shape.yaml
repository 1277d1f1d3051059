# expect: tests/gaits/bad/missing_shape.yaml:2:1: error: missing required key 'shape' in the gait file
gait: fourier
