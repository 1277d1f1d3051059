# expect: tests/specs/bad/expression_chained_power.yaml:9:28: error: chained '.' in expression 'L.L.L': add parentheses, .a.b..c or a..b.c.
# L^L^L is ambiguous (GiNaC rejects it with an internal message)
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L^L^L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
