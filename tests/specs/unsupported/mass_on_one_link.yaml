# expect: tests/specs/unsupported/mass_on_one_link.yaml:7:1: error: the link masses and inertias give a reduced Lagrangian matrix M that is singular at every
# a point mass on one link only: M is singular everywhere
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, mass: m, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
