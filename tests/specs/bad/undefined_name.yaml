# expect: tests/specs/bad/undefined_name.yaml:9:35: error: undefined name 'mass3'
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, mass: m}
  - {name: middle, length: L, mass: m}
  - {name: back, length: L, mass: mass3}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
