# expect: tests/specs/bad/default_outside_domain.yaml:4:24: error: parameter 'L': default -0.16 is outside the domain 'positive'. it must be > 0
model: snake
parameters:
  - {name: L, default: -0.16, unit: m}
links:
  - {name: front, length: L, mass: m, wheel: {}}
  - {name: middle, length: L, mass: m, wheel: {}}
  - {name: back, length: L, mass: m, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
