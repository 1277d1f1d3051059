# expect: tests/specs/bad/wheel_duplicate_key.yaml:9:42: error: duplicate key 'wheel' in link .first at line 9.
# two wheels at the same point of one link
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
