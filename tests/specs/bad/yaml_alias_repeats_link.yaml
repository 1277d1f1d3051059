# expect: tests/specs/bad/yaml_alias_repeats_link.yaml:8:15: error: duplicate link name 'front' .first declared at line 8.
# the same link three times through an alias
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - &f {name: front, length: L, wheel: {}}
  - *f
  - *f
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
