# expect: tests/specs/bad/lagrangian_entry_nan.yaml:17:8: error: '.nan' is not a finite number. every value must be finite
# a NaN entry
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
lagrangian:
  matrix:
    - [.nan, 0, 0, 0, 0]
    - [0, m, 0, 0, 0]
    - [0, 0, m, 0, 0]
    - [0, 0, 0, m, 0]
    - [0, 0, 0, 0, m]
