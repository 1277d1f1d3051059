# expect: tests/specs/unsupported/mixed_two_wheels.yaml:5:1: error: the model has 2 wheels.*mixed nonholonomic system
model: two_wheels
parameters:
  - {name: L, default: 0.1, unit: m}
links:
  - {name: a, length: L, wheel: {}}
  - {name: b, length: L}
  - {name: c, length: L, wheel: {}}
joints:
  - {name: r1}
  - {name: r2}
body_frame: {link: b}
