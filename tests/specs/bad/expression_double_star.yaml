# expect: tests/specs/bad/expression_double_star.yaml:9:28: error: syntax error in expression 'L..2': unexpected token, got: "."
# L**2 (write L^2)
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: "L**2", wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
