# expect: tests/specs/bad/duplicate_parameter.yaml:6:12: error: duplicate name 'L': already declared as a parameter at line 4
model: snake
parameters:
  - {name: L, default: 0.16}
  - {name: m, default: 0.05}
  - {name: L, default: 0.2}
links:
  - {name: front, length: L, mass: m, wheel: {}}
  - {name: middle, length: L, mass: m, wheel: {}}
  - {name: back, length: L, mass: m, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
