# expect: tests/specs/bad/lagrangian_indefinite_at_shape.yaml:17:5: error: the lagrangian matrix is not positive semidefinite at alpha1 = -1.3, alpha2 = -0.5
# indefinite where sin(alpha1) < 0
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
    - [0, 0, m, 0, 0]
    - [0, 0, 0, m*sin(alpha1), 0]
    - [0, 0, 0, 0, m]
