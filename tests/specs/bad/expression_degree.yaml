# expect: tests/specs/bad/expression_degree.yaml:9:28: error: expression 'L.13' has degree 13 in its variables. at most 12 is supported .high powers make the
# L^13: the derivation factors polynomials in the parameters
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L^13, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
