# expect: tests/specs/bad/parameter_description_line_break.yaml:5:43: error: 'description' must be one line .it contains a line break.
# a parameter description with a line break
model: snake
parameters:
  - {name: L, default: 0.16, description: "length\nint x;"}
  - {name: m, default: 0.05}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
