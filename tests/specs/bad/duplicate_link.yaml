# expect: tests/specs/bad/duplicate_link.yaml:9:12: error: duplicate link name 'front' .first declared at line 7.
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L}
  - {name: middle, length: L}
  - {name: front, length: L}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
