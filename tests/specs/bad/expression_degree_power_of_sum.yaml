# expect: tests/specs/bad/expression_degree_power_of_sum.yaml:9:28: error: expression '.L . m..1000' has degree 1000 in its variables. at most 12 is supported
# (L + m)^1000
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: (L + m)^1000, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
