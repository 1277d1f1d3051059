# expect: tests/specs/bad/default_not_number.yaml:4:24: error: parameter 'L': default must be a number, got '2.0.08'
model: snake
parameters:
  - {name: L, default: 2*0.08, unit: m}
links:
  - {name: front, length: L, mass: m, wheel: {}}
  - {name: middle, length: L, mass: m, wheel: {}}
  - {name: back, length: L, mass: m, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
