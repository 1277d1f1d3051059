# expect: tests/specs/bad/link_name_number.yaml:9:12: error: invalid name '2': a name must start with a letter and contain only letters, digits and '_'
# a number as a link name
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: 2, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: front}
