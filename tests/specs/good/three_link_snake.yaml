model: three_link_snake
description: Three-link kinematic snake (Liptak et al. 2016)
parameters:
  - {name: L, default: 0.16, unit: m, description: link length}
  - {name: m1, default: 0.05225, unit: kg}
  - {name: m2, default: 0.05225, unit: kg}
  - {name: m3, default: 0.05225, unit: kg}
  - {name: J1, default: 0.00007487727, unit: kg m^2}
  - {name: J2, default: 0.00007487727, unit: kg m^2}
  - {name: J3, default: 0.00007487727, unit: kg m^2}
links:
  - {name: front, length: L, mass: m1, inertia: J1, wheel: {}}
  - {name: middle, length: L, mass: m2, inertia: J2, wheel: {}}
  - {name: back, length: L, mass: m3, inertia: J3, wheel: {}}
joints:
  - {name: alpha1, sign: 1}
  - {name: alpha2, sign: 1}
body_frame: {link: middle}
