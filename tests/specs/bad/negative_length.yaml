# expect: tests/specs/bad/negative_length.yaml:9:26: error: link 'back': length evaluates to -0.1 at the default parameters. it must be > 0
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L}
  - {name: middle, length: L}
  - {name: back, length: L - 0.26}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
