# expect: tests/specs/bad/unknown_key_wheel.yaml:7:38: error: unknown key 'radius' in the wheel of link 'front'
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {radius: 0.01}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
