# expect: tests/specs/bad/too_many_links.yaml:6:1: error: too many links .13.. at most 12 are supported
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: l1, length: L}
  - {name: l2, length: L}
  - {name: l3, length: L}
  - {name: l4, length: L}
  - {name: l5, length: L}
  - {name: l6, length: L}
  - {name: l7, length: L}
  - {name: l8, length: L}
  - {name: l9, length: L}
  - {name: l10, length: L}
  - {name: l11, length: L}
  - {name: l12, length: L}
  - {name: l13, length: L}
joints:
  - {name: r1}
  - {name: r2}
  - {name: r3}
  - {name: r4}
  - {name: r5}
  - {name: r6}
  - {name: r7}
  - {name: r8}
  - {name: r9}
  - {name: r10}
  - {name: r11}
  - {name: r12}
body_frame: {link: l1}
