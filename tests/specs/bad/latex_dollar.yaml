# expect: tests/specs/bad/latex_dollar.yaml:5:37: error: 'latex' has an unescaped '.' .write ...
# would end math mode
model: snake
parameters:
  - {name: L, default: 0.16, latex: 'L$'}
  - {name: m, default: 0.05}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
