# expect: tests/specs/bad/unit_nul_escape.yaml:5:36: error: 'unit' contains a control character
# an escaped NUL
model: snake
parameters:
  - {name: L, default: 0.16, unit: "m\0"}
  - {name: m, default: 0.05}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
