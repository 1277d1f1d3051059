# expect: tests/specs/bad/inf_default.yaml:5:24: error: parameter 'm': default must be a finite number, got '-.inf'
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: -.inf, domain: real}
links:
  - {name: front, length: L, mass: m, wheel: {}}
  - {name: middle, length: L, mass: m, wheel: {}}
  - {name: back, length: L, mass: m, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
