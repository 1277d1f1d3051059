# expect: tests/specs/bad/wheel_scalar.yaml:9:38: error: 'wheel' must be a map .write 'wheel: ..' for a wheel with the default placement., not a scalar
# a wheel given as a boolean
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: true}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
