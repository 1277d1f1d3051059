# expect: tests/specs/bad/missing_links.yaml:2:1: error: missing required key 'links' in model spec
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
