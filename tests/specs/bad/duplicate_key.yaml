# expect: tests/specs/bad/duplicate_key.yaml:10:5: error: duplicate key 'length' in link .first at line 8.
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - name: front
    length: L
    mass: m
    length: 2*L
  - {name: middle, length: L}
  - {name: back, length: L}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
