# expect: tests/specs/bad/parameters_map.yaml:4:13: error: 'parameters' must be a list, not a map
# parameters as a map of defaults
model: snake
parameters: {L: 0.16, m: 0.05}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
