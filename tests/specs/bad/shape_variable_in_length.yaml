# expect: tests/specs/bad/shape_variable_in_length.yaml:8:28: error: 'alpha1' is a shape variable. length may depend on parameters only
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L}
  - {name: middle, length: L*cos(alpha1)}
  - {name: back, length: L}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
