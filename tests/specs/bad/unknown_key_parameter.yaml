# expect: tests/specs/bad/unknown_key_parameter.yaml:6:5: error: unknown key 'units' in parameter
model: snake
parameters:
  - name: L
    default: 0.16
    units: m
links:
  - {name: front, length: L, mass: m, wheel: {}}
  - {name: middle, length: L, mass: m, wheel: {}}
  - {name: back, length: L, mass: m, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
