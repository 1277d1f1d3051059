# expect: tests/specs/bad/joint_sign_x.yaml:12:26: error: joint 'alpha2': sign must be 1 or -1, got 'x'
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, mass: m, wheel: {}}
  - {name: middle, length: L, mass: m, wheel: {}}
  - {name: back, length: L, mass: m, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2, sign: x}
body_frame: {link: middle}
