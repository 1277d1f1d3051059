# expect: tests/specs/bad/length_exp_overflow.yaml:9:28: error: link 'middle': length is not finite at the default parameters
# exp(1000) is not a double
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L*exp(1000), wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
