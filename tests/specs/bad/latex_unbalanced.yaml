# expect: tests/specs/bad/latex_unbalanced.yaml:12:27: error: 'latex' has an unbalanced '.'
# breaks the LaTeX document
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1, latex: '\alpha_{1'}
  - {name: alpha2}
body_frame: {link: middle}
