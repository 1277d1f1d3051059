# expect: tests/specs/unsupported/overconstrained_four_wheels.yaml:5:1: error: the model has 4 wheels.*over-constrained
model: four_wheels
parameters:
  - {name: L, default: 0.1, unit: m}
links:
  - {name: a, length: L, wheel: {}}
  - {name: b, length: L, wheel: {}}
  - {name: c, length: L, wheel: {}}
  - {name: d, length: L, wheel: {}}
joints:
  - {name: r1}
  - {name: r2}
  - {name: r3}
body_frame: {link: b}
