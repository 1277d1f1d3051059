# expect: tests/specs/bad/undefined_in_body_position.yaml:14:38: error: undefined name 'offset'
# an undeclared parameter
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
body_frame: {link: middle, position: offset}
