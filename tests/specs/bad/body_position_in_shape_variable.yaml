# expect: tests/specs/bad/body_position_in_shape_variable.yaml:14:38: error: 'alpha1' is a shape variable. body_frame position may depend on parameters only
# a shape-dependent body frame
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle, position: alpha1*L}
