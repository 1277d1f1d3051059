# expect: tests/specs/bad/parameter_named_like_joint.yaml:12:12: error: duplicate name 'alpha2': already declared as a parameter at line 5
model: snake
parameters:
  - {name: L, default: 0.16}
  - {name: alpha2, default: 0.1, domain: real}
links:
  - {name: front, length: L, mass: m, wheel: {}}
  - {name: middle, length: L, mass: m, wheel: {}}
  - {name: back, length: L, mass: m, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
