# expect: tests/specs/unsupported/one_wheel.yaml:7:1: error: the model has 1 wheel, i.e. 1 no-slip constraint on SE.2. x 2 shape variables. fewer than 3 makes
# one wheel
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
