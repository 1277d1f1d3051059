# expect: tests/specs/bad/description_block_scalar.yaml:4:14: error: 'description' must be one line .it contains a line break.
# a literal block scalar keeps its inner line breaks
model: snake
description: |
  line one
  line two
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
