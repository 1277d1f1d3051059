# expect: tests/specs/bad/length_tan_pole.yaml:9:28: error: expression 'tan.pi/2.' is singular .tan at an odd multiple of pi/2.
# tan(pi/2)
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: tan(pi/2), wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
