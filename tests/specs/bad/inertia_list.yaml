# expect: tests/specs/bad/inertia_list.yaml:9:40: error: 'inertia' must be an expression, not a list
# an inertia tensor instead of a scalar
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, inertia: [[1, 0], [0, 1]], wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
