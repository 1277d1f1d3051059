# expect: tests/specs/bad/description_line_break.yaml:4:14: error: 'description' must be one line .it contains a line break.
# would break out of the generated header's comment
model: snake
description: "three links\n#error injected"
parameters:
  - {name: L, default: 0.16}
  - {name: m, default: 0.05}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
