# expect: tests/specs/bad/length_power_overflow.yaml:9:28: error: link 'middle': length is not finite at the default parameters
# L^-1000 overflows (and is of too high degree)
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: 1/(m^2*L^2)^2*1e300, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
