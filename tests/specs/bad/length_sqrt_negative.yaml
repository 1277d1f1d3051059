# expect: tests/specs/bad/length_sqrt_negative.yaml:9:28: error: link 'middle': length is not real at the default parameters
# not real at the defaults
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: sqrt(-L), wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
