# expect: tests/specs/bad/name_macro_prefix.yaml:5:12: error: invalid name 'M_PI': it is .or looks like. a C/C.. library macro, which the generated code cannot
# M_PI is a <cmath> macro
model: snake
parameters:
  - {name: M_PI, default: 3.14}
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
