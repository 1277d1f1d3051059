# expect: tests/specs/bad/body_position_nan.yaml:14:38: error: '.nan' is not a finite number. every value must be finite
# a NaN body-frame position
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
body_frame: {link: middle, position: .nan}
