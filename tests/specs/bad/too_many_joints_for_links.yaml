# expect: tests/specs/bad/too_many_joints_for_links.yaml:11:1: error: expected 2 joints for 3 links, found 3
# 3 joints for 3 links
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
  - {name: alpha2}
  - {name: alpha3}
body_frame: {link: middle}
