# expect: tests/specs/bad/default_null.yaml:5:15: error: parameter 'L': default must be a number, not null
# an empty default
model: snake
parameters:
  - {name: L, default: }
  - {name: m, default: 0.05}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
