# expect: tests/specs/bad/default_list.yaml:5:24: error: parameter 'L': default must be a number, not a list
# a default given as a list
model: snake
parameters:
  - {name: L, default: [0.16]}
  - {name: m, default: 0.05}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
