# expect: tests/specs/bad/unknown_key_link.yaml:10:5: error: unknown key 'lenght' in link. expected one of: name, length, mass, inertia, com, wheel
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - name: front
    length: L
  - name: middle
    lenght: L
  - name: back
    length: L
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
