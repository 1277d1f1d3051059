# expect: tests/specs/bad/parameter_named_Defaults.yaml:5:12: error: invalid name 'Defaults': it is used by the generated Params struct .Scalar Params Defaults
# Params::Defaults()
model: snake
parameters:
  - {name: Defaults, default: 0.16}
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
