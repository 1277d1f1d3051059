# expect: tests/specs/bad/parameter_named_Scalar.yaml:5:12: error: invalid name 'Scalar': it is used by the generated Params struct .Scalar Params Defaults are
# the Params<Scalar> template parameter
model: snake
parameters:
  - {name: Scalar, default: 0.16}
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
