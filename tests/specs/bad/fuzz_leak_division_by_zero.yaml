# expect: tests/specs/bad/fuzz_leak_division_by_zero.yaml:20:19: error: division by zero in expression 'm.L/0.cos.alpha1.'
# found by fuzz_spec_parser: GiNaC leaked the power node 0^-1 whose evaluation threw (fixed: checked before GiNaC builds it)
# A user-supplied reduced Lagrangian (5 x 5 for two shape variables), depending on alpha1.
model: with_lagrangian
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
  - {name: J, default: 0.0001, unit: kg m^2}
links:
  - {name: front, length: L, mass: m, inertia: J, wheel: {}}
  - {name: middle, length: L, mass: m, inertia: J, wheel: {}}
  - {name: back, length: L, mass: m, inertia: J, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
lagrangian:
  matrix:
    - [3*m, 0, 0, 0, 0]
    - [0, 3*m, 0, m*L/0*cos(alpha1), 0]
    - [0, 0, 3*J + m*L^2, J, J]
    - [0, m*L/2*cos(alpha1), J, J + m*L^2/4, 0]
    - [0, 0, J, 0, J + m*L^2/4]
