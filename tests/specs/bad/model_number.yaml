# expect: tests/specs/bad/model_number.yaml:3:8: error: invalid name '42': a name must start with a letter and contain only letters, digits and '_'
# a number is no identifier
model: 42
parameters:
  - {name: L, default: 0.16}
  - {name: m, default: 0.05}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
