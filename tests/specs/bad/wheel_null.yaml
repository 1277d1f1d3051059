# expect: tests/specs/bad/wheel_null.yaml:9:31: error: 'wheel' must be a map .write 'wheel: ..' for a wheel with the default placement., not null
# an empty wheel value
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: }
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
