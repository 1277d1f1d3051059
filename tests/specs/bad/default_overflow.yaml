# expect: tests/specs/bad/default_overflow.yaml:5:24: error: parameter 'L': default '1e400' is out of range for a double
# 1e400
model: snake
parameters:
  - {name: L, default: 1e400}
  - {name: m, default: 0.05}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
