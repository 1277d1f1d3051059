# expect: tests/specs/bad/nan_default.yaml:4:24: error: parameter 'L': default must be a finite number, got '.nan'
model: snake
parameters:
  - {name: L, default: .nan, unit: m}
links:
  - {name: front, length: L, mass: m, wheel: {}}
  - {name: middle, length: L, mass: m, wheel: {}}
  - {name: back, length: L, mass: m, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
