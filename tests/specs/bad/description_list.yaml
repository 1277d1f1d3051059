# expect: tests/specs/bad/description_list.yaml:4:14: error: 'description' must be a string, not a list
# a description given as a list
model: snake
description: [a, b]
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
