# expect: tests/specs/bad/missing_length.yaml:8:5: error: missing required key 'length' in link 'middle'
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L}
  - name: middle
    mass: m
  - {name: back, length: L}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
