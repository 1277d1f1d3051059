# expect: tests/specs/bad/unknown_key_joint.yaml:12:20: error: unknown key 'sing' in joint. expected one of: name, sign, latex, actuated, spring, damping
# a misspelt joint key
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1, sing: -1}
  - {name: alpha2}
body_frame: {link: middle}
