# expect: tests/specs/bad/inertia_overflow.yaml:9:40: error: link 'middle': inertia is not finite at the default parameters
# not finite at the defaults
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, inertia: m*exp(800), wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
