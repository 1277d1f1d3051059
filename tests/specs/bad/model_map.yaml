# expect: tests/specs/bad/model_map.yaml:3:8: error: 'model' must be a string, not a map
# a model name given as a map
model: {name: snake}
parameters:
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
