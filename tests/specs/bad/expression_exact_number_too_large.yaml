# expect: tests/specs/bad/expression_exact_number_too_large.yaml:9:28: error: expression 'L..10.300..1000' has a number too large to compute exactly
# (10^300)^1000 would have 300000 digits
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L*(10^300)^1000, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
