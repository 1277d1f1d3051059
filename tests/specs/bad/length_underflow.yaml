# expect: tests/specs/bad/length_underflow.yaml:9:28: error: link 'middle': length evaluates to 1.6E-601 at the default parameters, below the double-precision
# positive, but 0 in double precision
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L*1e-300*1e-300, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
