# expect: tests/specs/unsupported/inertia_on_one_link.yaml:8:1: error: the link masses and inertias give a reduced Lagrangian matrix M that is singular at
# an inertia on one link only
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
  - {name: J, default: 0.0001}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, inertia: J, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
