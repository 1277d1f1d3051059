# expect: tests/specs/bad/lagrangian_entry_degree.yaml:17:8: error: expression '.sin.alpha1. . cos.alpha2. . m..1000' has degree 1000 in its variables. at most
# a degree-1000 entry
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
    - [(sin(alpha1) + cos(alpha2) + m)^1000, 0, 0, 0, 0]
    - [0, m, 0, 0, 0]
    - [0, 0, m, 0, 0]
    - [0, 0, 0, m, 0]
    - [0, 0, 0, 0, m]
