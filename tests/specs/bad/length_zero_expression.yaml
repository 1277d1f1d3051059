# expect: tests/specs/bad/length_zero_expression.yaml:9:28: error: link 'middle': length evaluates to 0 at the default parameters. it must be > 0
# L - L is exactly 0
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L - L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
