# expect: tests/specs/bad/expression_degree_product.yaml:9:28: error: expression '.L . 1.m...L . 2.m...L . 3.m...L . 4.m...L . 5.m...L . 6....' has degree 20
# a product of 20 distinct factors
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: (L + 1*m)*(L + 2*m)*(L + 3*m)*(L + 4*m)*(L + 5*m)*(L + 6*m)*(L + 7*m)*(L + 8*m)*(L + 9*m)*(L + 10*m)*(L + 11*m)*(L + 12*m)*(L + 13*m)*(L + 14*m)*(L + 15*m)*(L + 16*m)*(L + 17*m)*(L + 18*m)*(L + 19*m)*(L + 20*m), wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
