# expect: tests/specs/bad/unknown_body_link.yaml:14:9: error: body_frame link 'head' is not a link of the model
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, mass: m, wheel: {}}
  - {name: middle, length: L, mass: m, wheel: {}}
  - {name: back, length: L, mass: m, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame:
  link: head
