# expect: tests/specs/bad/joint_sign_2.yaml:11:26: error: joint 'alpha1': sign must be 1 or -1, got '2'
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, mass: m, wheel: {}}
  - {name: middle, length: L, mass: m, wheel: {}}
  - {name: back, length: L, mass: m, wheel: {}}
joints:
  - {name: alpha1, sign: 2}
  - {name: alpha2}
body_frame: {link: middle}
