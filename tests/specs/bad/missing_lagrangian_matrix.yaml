# expect: tests/specs/bad/missing_lagrangian_matrix.yaml:15:13: error: missing required key 'matrix' in lagrangian
# an empty lagrangian map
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
lagrangian: {}
