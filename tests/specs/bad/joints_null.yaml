# expect: tests/specs/bad/joints_null.yaml:11:1: error: 'joints' must be a list, not null
# an empty joints key
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
body_frame: {link: middle}
