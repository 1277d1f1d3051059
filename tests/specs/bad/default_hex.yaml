# expect: tests/specs/bad/default_hex.yaml:5:24: error: parameter 'L': default must be a number, got '0x10'
# hexadecimal is not a decimal number
model: snake
parameters:
  - {name: L, default: 0x10}
  - {name: m, default: 0.05}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
