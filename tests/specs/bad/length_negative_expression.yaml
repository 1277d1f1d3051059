# expect: tests/specs/bad/length_negative_expression.yaml:9:28: error: link 'middle': length evaluates to -0.16 at the default parameters. it must be > 0
# negative at the defaults
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L - 2*m*L/m, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
