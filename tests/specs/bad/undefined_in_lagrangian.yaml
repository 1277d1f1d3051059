# expect: tests/specs/bad/undefined_in_lagrangian.yaml:19:14: error: undefined name 'J'
# J was never declared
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
    - [m, 0, 0, 0, 0]
    - [0, m, 0, 0, 0]
    - [0, 0, J, 0, 0]
    - [0, 0, 0, m, 0]
    - [0, 0, 0, 0, m]
