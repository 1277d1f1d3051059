# expect: tests/specs/bad/length_literal_exponent_digits.yaml:9:28: error: numeric literal '1e99999999' is out of range
# an absurd exponent
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: 1e99999999*L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
