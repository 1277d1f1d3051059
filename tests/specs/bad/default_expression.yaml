# expect: tests/specs/bad/default_expression.yaml:5:24: error: parameter 'L': default must be a number, got '1/6'
# a default must be a number, not an expression
model: snake
parameters:
  - {name: L, default: 1/6}
  - {name: m, default: 0.05}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
