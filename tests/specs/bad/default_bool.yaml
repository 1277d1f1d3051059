# expect: tests/specs/bad/default_bool.yaml:5:24: error: parameter 'L': default must be a number, got 'true'
# a boolean default
model: snake
parameters:
  - {name: L, default: true}
  - {name: m, default: 0.05}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
