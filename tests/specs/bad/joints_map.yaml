# expect: tests/specs/bad/joints_map.yaml:11:9: error: 'joints' must be a list, not a map
# joints as a map
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints: {alpha1: 1, alpha2: 1}
body_frame: {link: middle}
