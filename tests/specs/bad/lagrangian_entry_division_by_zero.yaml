# expect: tests/specs/bad/lagrangian_entry_division_by_zero.yaml:17:8: error: division by zero in expression '1/.alpha1 - alpha1.'
# 1/(alpha1 - alpha1)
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
    - [1/(alpha1 - alpha1), 0, 0, 0, 0]
    - [0, m, 0, 0, 0]
    - [0, 0, m, 0, 0]
    - [0, 0, 0, m, 0]
    - [0, 0, 0, 0, m]
