# expect: tests/specs/bad/links_not_list.yaml:6:8: error: 'links' must be a list, not a scalar
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links: front
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
