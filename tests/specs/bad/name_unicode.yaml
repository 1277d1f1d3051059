# expect: tests/specs/bad/name_unicode.yaml:12:12: error: invalid name '
# a Greek letter
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: α_1}
  - {name: alpha2}
body_frame: {link: middle}
