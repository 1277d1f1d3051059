# expect: tests/specs/bad/mass_in_shape_variable.yaml:9:37: error: 'alpha2' is a shape variable. mass may depend on parameters only
# a shape-dependent mass
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, mass: m*cos(alpha2), wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
