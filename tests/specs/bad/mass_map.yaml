# expect: tests/specs/bad/mass_map.yaml:9:37: error: 'mass' must be an expression, not a map
# a mass given as a map
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, mass: {value: m, unit: kg}, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
