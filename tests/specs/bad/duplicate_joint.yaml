# expect: tests/specs/bad/duplicate_joint.yaml:13:12: error: duplicate name 'alpha1': already declared as a shape variable at line 12
# two joints with one name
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
  - {name: alpha1}
body_frame: {link: middle}
