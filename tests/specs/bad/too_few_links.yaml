# expect: tests/specs/bad/too_few_links.yaml:6:1: error: too few links .1.. at least 2 are needed
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
joints: []
body_frame: {link: front}
