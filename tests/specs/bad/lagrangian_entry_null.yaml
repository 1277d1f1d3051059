# expect: tests/specs/bad/lagrangian_entry_null.yaml:17:8: error: lagrangian matrix entry .1,1. must be an expression, not null
# an empty entry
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
    - [~, 0, 0, 0, 0]
    - [0, m, 0, 0, 0]
    - [0, 0, m, 0, 0]
    - [0, 0, 0, m, 0]
    - [0, 0, 0, 0, m]
