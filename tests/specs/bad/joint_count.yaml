# expect: tests/specs/bad/joint_count.yaml:10:1: error: expected 2 joints for 3 links, found 1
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
body_frame: {link: middle}
