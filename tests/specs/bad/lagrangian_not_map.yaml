# expect: tests/specs/bad/lagrangian_not_map.yaml:15:13: error: 'lagrangian' must be a map, not a list
# a lagrangian given as a list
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
body_frame: {link: middle}
lagrangian: [1, 2]
