# expect: tests/specs/bad/length_map.yaml:8:13: error: 'length' must be an expression, not a map
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - name: front
    length: {value: L}
  - {name: middle, length: L}
  - {name: back, length: L}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
