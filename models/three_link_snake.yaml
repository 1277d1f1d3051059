# The three-link kinematic snake of Lipták et al., "Base Space of Nonholonomic System" (2016):
# three links of length L, wheels at the link centres with axles perpendicular to the links,
# body frame at the centre of the middle link. Front link heading theta + alpha1, back link
# heading theta - alpha2. Masses and inertias (about the link centres) are per link; the
# defaults split the paper's total mass m = 0.05225 kg evenly and use J = 7.487727e-5 kg m^2.
model: three_link_snake
description: Three-link kinematic snake of Liptak et al. (2016), exact link Lagrangian
parameters:
  - {name: L, default: 0.16, unit: m, description: link length}
  - {name: m1, default: 0.05225, unit: kg, description: mass of the front link}
  - {name: m2, default: 0.05225, unit: kg, description: mass of the middle link}
  - {name: m3, default: 0.05225, unit: kg, description: mass of the back link}
  - {name: J1, default: 0.00007487727, unit: kg m^2, description: inertia of the front link about its centre}
  - {name: J2, default: 0.00007487727, unit: kg m^2, description: inertia of the middle link about its centre}
  - {name: J3, default: 0.00007487727, unit: kg m^2, description: inertia of the back link about its centre}
links:
  - {name: front, length: L, mass: m1, inertia: J1, wheel: {}}
  - {name: middle, length: L, mass: m2, inertia: J2, wheel: {}}
  - {name: back, length: L, mass: m3, inertia: J3, wheel: {}}
joints:
  - {name: alpha1, sign: 1}   # alpha1 = phi_front - phi_middle
  - {name: alpha2, sign: 1}   # alpha2 = phi_middle - phi_back
body_frame: {link: middle, position: 0}
