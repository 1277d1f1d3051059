# expect: tests/specs/bad/missing_default.yaml:4:5: error: missing required key 'default' in parameter 'L'
model: snake
parameters:
  - {name: L, unit: m}
links:
  - {name: front, length: L, mass: m, wheel: {}}
  - {name: middle, length: L, mass: m, wheel: {}}
  - {name: back, length: L, mass: m, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
