# expect: tests/specs/bad/missing_joint_name.yaml:12:5: error: missing required key 'name' in joint
# a joint without a name
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {sign: 1}
  - {name: alpha2}
body_frame: {link: middle}
