# expect: tests/specs/bad/unknown_function.yaml:9:28: error: function 'foo' is not available. expressions may use sin, cos, tan, exp, log, sqrt
# foo is not a function
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: foo(L), wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
