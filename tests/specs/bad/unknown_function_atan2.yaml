# expect: tests/specs/bad/unknown_function_atan2.yaml:9:51: error: function 'atan2' is not available. expressions may use sin, cos, tan, exp, log, sqrt
# atan2 is not available
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {axle_angle: "atan2(m, L)"}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
