# The paper's geometry with its simplified Lagrangian, eq. (20), exactly as printed:
#   l = 1/2 v^T M v,  v = (xi_x, xi_y, xi_theta, alpha1dot, alpha2dot).
# NOTE: the printed matrix couples theta and alpha2 with +J, which is the sign of a back link
# with heading theta + alpha2 and contradicts the paper's own constraint (4); it also drops every
# translation-rotation coupling. It is offered as printed, for comparison (docs/paper-differences.md).
model: three_link_snake_paper
description: Three-link snake of Liptak et al. (2016) with the simplified Lagrangian (20) as printed
parameters:
  - {name: L, default: 0.16, unit: m, description: link length}
  - {name: m, default: 0.05225, unit: kg, description: total mass (paper)}
  - {name: J, default: 0.00007487727, unit: kg m^2, description: moment of inertia (paper)}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1, sign: 1}
  - {name: alpha2, sign: 1}
body_frame: {link: middle}
lagrangian:
  matrix:
    - [3*m, 0,   0,   0, 0]
    - [0,   3*m, 0,   0, 0]
    - [0,   0,   5*J, J, J]
    - [0,   0,   J,   J, 0]
    - [0,   0,   J,   0, J]
