# expect: tests/specs/bad/expression_unbalanced_close.yaml:9:28: error: syntax error in expression 'L.': expected EOF, got: "."
# L)
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: "L)", wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
