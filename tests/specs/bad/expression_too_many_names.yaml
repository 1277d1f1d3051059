# expect: tests/specs/bad/expression_too_many_names.yaml:25:28: error: expression 'p0.p1.p2.p3.p4.p5.p6.p7.p8.p9.p10.p11.p12.p13.p14.p15.p16' uses 17 distinct
# 17 distinct parameters in one expression
model: snake
parameters:
  - {name: p0, default: 0.01}
  - {name: p1, default: 0.01}
  - {name: p2, default: 0.01}
  - {name: p3, default: 0.01}
  - {name: p4, default: 0.01}
  - {name: p5, default: 0.01}
  - {name: p6, default: 0.01}
  - {name: p7, default: 0.01}
  - {name: p8, default: 0.01}
  - {name: p9, default: 0.01}
  - {name: p10, default: 0.01}
  - {name: p11, default: 0.01}
  - {name: p12, default: 0.01}
  - {name: p13, default: 0.01}
  - {name: p14, default: 0.01}
  - {name: p15, default: 0.01}
  - {name: p16, default: 0.01}
  - {name: L, default: 0.16}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: p0+p1+p2+p3+p4+p5+p6+p7+p8+p9+p10+p11+p12+p13+p14+p15+p16, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
