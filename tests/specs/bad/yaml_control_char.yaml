# expect: tests/specs/bad/yaml_control_char.yaml:4:20: error: control character 0x07 in the spec .YAML allows only tab, line feed and carriage return. write
# a raw control character inside a quoted string
model: snake
description: "bell "
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
