# expect: tests/specs/bad/exponent_too_large.yaml:7:28: error: exponent 1e.09 in expression '2.*' is too large
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
links:
  - {name: front, length: L}
  - {name: middle, length: 2^(10^9)*L}
  - {name: back, length: L}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
