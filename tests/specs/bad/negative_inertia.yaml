# expect: tests/specs/bad/negative_inertia.yaml:8:40: error: link 'middle': inertia evaluates to -0.04872 at the default parameters. it must be >= 0
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L}
  - {name: middle, length: L, inertia: m*(L^2 - 1)}
  - {name: back, length: L}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
