# expect: tests/specs/bad/expression_syntax.yaml:8:28: error: syntax error in expression '2.*: unexpected token, got: EOF
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L}
  - {name: middle, length: "2*(L + "}
  - {name: back, length: L}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
