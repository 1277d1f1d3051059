# expect: tests/specs/unsupported/masses_cancel_at_zero.yaml:7:1: error: the link masses and inertias give a reduced Lagrangian matrix M that is singular at
# m - m is structurally zero
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, mass: m, inertia: m*L^2/12, wheel: {}}
  - {name: middle, length: L, mass: m - m, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
