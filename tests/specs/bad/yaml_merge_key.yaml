# expect: tests/specs/bad/yaml_merge_key.yaml:9:6: error: unknown key '<<' in link. expected one of: name, length, mass, inertia, com, wheel
# merge keys are not supported: '<<' is an unknown key
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - &f {name: front, length: L, wheel: {}}
  - {<<: *f, name: middle}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
