# expect: tests/specs/bad/length_zero_to_zero.yaml:9:28: error: 0.0 is undefined in expression 'L.0.0'
# 0^0 is undefined
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L*0^0, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
