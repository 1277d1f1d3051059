# expect: tests/specs/bad/length_exp_tower.yaml:9:28: error: link 'middle': length is not finite at the default parameters
# exp(exp(exp(100))) cannot even be evaluated
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: exp(exp(exp(100))), wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
