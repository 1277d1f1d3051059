# expect: tests/specs/bad/name_yaml_null.yaml:5:6: error: 'name' must be a string, not null
# a parameter called NULL is YAML's null
model: snake
parameters:
  - {name: NULL, default: 0.16}
  - {name: L, default: 0.16}
  - {name: m, default: 0.05}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
