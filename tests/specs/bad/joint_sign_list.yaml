# expect: tests/specs/bad/joint_sign_list.yaml:12:26: error: joint 'alpha1': sign must be 1 or -1, got a list
# a sign given as a list
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1, sign: [1]}
  - {name: alpha2}
body_frame: {link: middle}
