# expect: tests/specs/bad/default_outside_nonnegative.yaml:5:24: error: parameter 'm': default -0.5 is outside the domain 'nonnegative'. it must be >= 0
model: snake
parameters:
  - {name: L, default: 0.16}
  - {name: m, default: -0.5, domain: nonnegative}
links:
  - {name: front, length: L, mass: m, wheel: {}}
  - {name: middle, length: L, mass: m, wheel: {}}
  - {name: back, length: L, mass: m, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
