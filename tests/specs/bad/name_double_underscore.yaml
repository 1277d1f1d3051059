# expect: tests/specs/bad/name_double_underscore.yaml:5:12: error: invalid name 'L__1': names containing '__' are reserved in C..
# reserved in C++
model: snake
parameters:
  - {name: L__1, default: 0.16}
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
