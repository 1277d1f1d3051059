# expect: tests/specs/bad/parameter_not_map.yaml:5:5: error: each entry of 'parameters' must be a map, not a scalar
# a bare parameter name
model: snake
parameters:
  - L
  - {name: m, default: 0.05}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
