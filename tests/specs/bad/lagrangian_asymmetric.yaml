# expect: tests/specs/bad/lagrangian_asymmetric.yaml:19:11: error: the lagrangian matrix is not symmetric: entry .4,2. .m.L.sin.alpha1.. differs from entry .2,4.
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
    - [3*m, 0, 0, 0, 0]
    - [0, 3*m, 0, m*L*cos(alpha1), 0]
    - [0, 0, m*L^2, 0, 0]
    - [0, m*L*sin(alpha1), 0, m*L^2, 0]
    - [0, 0, 0, 0, m*L^2]
