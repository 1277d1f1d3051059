# expect: tests/specs/bad/yaml_bom_inside.yaml:4:1: error: byte order mark .U.FEFF. inside the spec
# a byte order mark after the start
model: snake
﻿parameters:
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
