# expect: tests/specs/bad/lagrangian_matrix_scalar.yaml:15:22: error: 'matrix' must be a list of rows, not a scalar
# a scalar matrix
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
lagrangian: {matrix: m}
