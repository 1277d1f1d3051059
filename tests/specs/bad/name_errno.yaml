# expect: tests/specs/bad/name_errno.yaml:12:12: error: invalid name 'errno': it is .or looks like. a C/C.. library macro, which the generated code cannot use
# errno is a macro
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: errno}
  - {name: alpha2}
body_frame: {link: middle}
