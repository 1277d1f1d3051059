# expect: tests/specs/bad/length_literal_overflow.yaml:9:28: error: numeric literal '1e400' is out of range .nonzero literals must lie between 1e-300 and 1e300
# 1e400 is not a double
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: 1e400*L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
