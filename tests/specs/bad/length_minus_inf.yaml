# expect: tests/specs/bad/length_minus_inf.yaml:9:28: error: '.Inf' is not a finite number. every value must be finite
# YAML's -.Inf
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: -.Inf, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
