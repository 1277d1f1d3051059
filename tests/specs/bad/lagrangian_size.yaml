# expect: tests/specs/bad/lagrangian_size.yaml:16:5: error: the lagrangian matrix must be 5 x 5 .3 . 2 shape variables.. but it has 3 rows
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, mass: m, wheel: {}}
  - {name: middle, length: L, mass: m, wheel: {}}
  - {name: back, length: L, mass: m, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
lagrangian:
  matrix:
    - [m, 0, 0]
    - [0, m, 0]
    - [0, 0, m]
