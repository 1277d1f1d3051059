# The paper's geometry without masses or a Lagrangian: kinematics only (no dynamics quantities).
model: massless_snake
parameters:
  - {name: L, default: 0.16, unit: m}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
