# expect: tests/specs/bad/body_frame_scalar.yaml:14:13: error: 'body_frame' must be a map, not a scalar
# body_frame given as the link name
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: middle
