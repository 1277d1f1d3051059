# expect: tests/specs/unsupported/five_wheels.yaml:6:1: error: the model has 5 wheels, i.e. 5 no-slip constraints on SE.2. x 4 shape variables. more than 3
# five links, five wheels
model: s
parameters:
  - {name: L, default: 0.16}
links:
  - {name: l0, length: L, wheel: {}}
  - {name: l1, length: L, wheel: {}}
  - {name: l2, length: L, wheel: {}}
  - {name: l3, length: L, wheel: {}}
  - {name: l4, length: L, wheel: {}}
joints:
  - {name: r0}
  - {name: r1}
  - {name: r2}
  - {name: r3}
body_frame: {link: l2}
