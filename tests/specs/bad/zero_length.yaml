# expect: tests/specs/bad/zero_length.yaml:8:28: error: link 'middle': length evaluates to 0 at the default parameters. it must be > 0
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L}
  - {name: middle, length: 0}
  - {name: back, length: L}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
