# expect: tests/specs/bad/expression_degree_nested_power.yaml:9:28: error: exponent 1e.06 in expression '..L . m..1000..1000' is too large .at most 1000 in
# ((L + m)^1000)^1000 = (L + m)^1000000
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: ((L + m)^1000)^1000, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
