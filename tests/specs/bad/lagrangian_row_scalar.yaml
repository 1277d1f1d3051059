# expect: tests/specs/bad/lagrangian_row_scalar.yaml:17:7: error: row 1 of the lagrangian matrix must be a list, not a scalar
# a row that is a scalar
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
lagrangian:
  matrix:
    - m
    - [0, m, 0, 0, 0]
    - [0, 0, m, 0, 0]
    - [0, 0, 0, m, 0]
    - [0, 0, 0, 0, m]
