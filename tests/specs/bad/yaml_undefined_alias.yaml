# expect: tests/specs/bad/yaml_undefined_alias.yaml:9:28: error: invalid YAML: the referenced anchor is not defined
# an alias without an anchor
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: *len, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
