# expect: tests/specs/unsupported/twelve_wheels.yaml:6:1: error: the model has 12 wheels, i.e. 12 no-slip constraints on SE.2. x 11 shape variables. more than
# 12 links, 12 wheels: rejected before the (slow) 12-link geometry
model: s
parameters:
  - {name: L, default: 0.16}
links:
  - {name: l0, length: L, wheel: {}}
  - {name: l1, length: L, wheel: {}}
  - {name: l2, length: L, wheel: {}}
  - {name: l3, length: L, wheel: {}}
  - {name: l4, length: L, wheel: {}}
  - {name: l5, length: L, wheel: {}}
  - {name: l6, length: L, wheel: {}}
  - {name: l7, length: L, wheel: {}}
  - {name: l8, length: L, wheel: {}}
  - {name: l9, length: L, wheel: {}}
  - {name: l10, length: L, wheel: {}}
  - {name: l11, length: L, wheel: {}}
joints:
  - {name: r0}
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
body_frame: {link: l1}
