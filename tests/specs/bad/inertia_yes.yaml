# expect: tests/specs/bad/inertia_yes.yaml:9:40: error: undefined name 'yes'
# YAML 1.1 boolean 'yes' is not a name either
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, inertia: yes, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
