# expect: tests/specs/unsupported/no_wheels.yaml:7:1: error: the model has 0 wheels, i.e. 0 no-slip constraints on SE.2. x 2 shape variables. fewer than 3
# no wheel at all
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L}
  - {name: middle, length: L}
  - {name: back, length: L}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
