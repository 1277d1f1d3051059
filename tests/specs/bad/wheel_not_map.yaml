# expect: tests/specs/bad/wheel_not_map.yaml:7:37: error: 'wheel' must be a map
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: yes}
  - {name: middle, length: L}
  - {name: back, length: L}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
