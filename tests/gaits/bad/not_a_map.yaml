# expect: tests/gaits/bad/not_a_map.yaml:2:1: error: the gait file must be a map with keys gait and shape, not a list
- gait: fourier
