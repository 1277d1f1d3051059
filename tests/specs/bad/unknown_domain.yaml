# expect: tests/specs/bad/unknown_domain.yaml:4:38: error: parameter 'L': unknown domain 'negative'
model: snake
parameters:
  - {name: L, default: 0.16, domain: negative}
links:
  - {name: front, length: L, mass: m, wheel: {}}
  - {name: middle, length: L, mass: m, wheel: {}}
  - {name: back, length: L, mass: m, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
