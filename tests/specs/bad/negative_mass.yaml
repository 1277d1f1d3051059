# expect: tests/specs/bad/negative_mass.yaml:7:36: error: link 'front': mass evaluates to -0.05 at the default parameters. it must be >= 0
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, mass: -m}
  - {name: middle, length: L}
  - {name: back, length: L}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
