# expect: tests/specs/bad/wheel_axle_overflow.yaml:9:51: error: link 'middle': wheel axle_angle is not finite at the default parameters
# a non-finite axle angle
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {axle_angle: exp(1e3)}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
