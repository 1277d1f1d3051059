# expect: tests/specs/bad/wheel_lateral_map.yaml:9:48: error: 'lateral' must be an expression, not a map
# a lateral offset given as a map
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {lateral: {value: 0}}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
