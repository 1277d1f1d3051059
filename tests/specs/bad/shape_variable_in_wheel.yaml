# expect: tests/specs/bad/shape_variable_in_wheel.yaml:7:50: error: 'alpha2' is a shape variable. wheel axle_angle may depend on parameters only
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {axle_angle: alpha2/2}}
  - {name: middle, length: L}
  - {name: back, length: L}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
