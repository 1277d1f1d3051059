# expect: tests/specs/bad/joint_not_map.yaml:12:5: error: each entry of 'joints' must be a map, not a scalar
# joints given as bare names
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - alpha1
  - alpha2
body_frame: {link: middle}
