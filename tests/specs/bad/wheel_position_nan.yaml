# expect: tests/specs/bad/wheel_position_nan.yaml:9:49: error: '.nan' is not a finite number. every value must be finite
# a NaN wheel position
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {position: .nan}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
