# expect: tests/specs/bad/description_trailing_backslash.yaml:4:14: error: 'description' must not end with a backslash
# would continue the generated // comment onto the next line
model: snake
description: "C:\\snakes\\"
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
