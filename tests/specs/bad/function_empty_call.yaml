# expect: tests/specs/bad/function_empty_call.yaml:9:28: error: function 'cos' needs an argument, e.g. cos.x.
# cos() (crashes GiNaC's parser)
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L*cos(), wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
