# expect: tests/specs/bad/expression_huge_exponent.yaml:9:28: error: exponent 1e.06 in expression 'L.1000000' is too large .at most 1000 in magnitude.
# L^1000000
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L^1000000, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
