# expect: tests/specs/bad/length_division_by_zero_at_defaults.yaml:9:28: error: link 'middle': length cannot be evaluated at the default parameters .division
# singular only at the default parameters
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: 1/(m - 0.05), wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
