# expect: tests/specs/bad/reserved_name.yaml:5:12: error: invalid name 'theta': it is reserved
model: snake
parameters:
  - {name: L, default: 0.16}
  - {name: theta, default: 0.1, domain: real}
links:
  - {name: front, length: L, mass: m, wheel: {}}
  - {name: middle, length: L, mass: m, wheel: {}}
  - {name: back, length: L, mass: m, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
