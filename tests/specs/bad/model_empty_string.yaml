# expect: tests/specs/bad/model_empty_string.yaml:3:8: error: invalid name '': a name must start with a letter and contain only letters, digits and '_'
# an empty string
model: ""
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
