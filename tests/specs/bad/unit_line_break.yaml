# expect: tests/specs/bad/unit_line_break.yaml:5:36: error: 'unit' must be one line .it contains a line break.
# a unit with a line break
model: snake
parameters:
  - {name: L, default: 0.16, unit: "m\r\nstatic_assert(false);"}
  - {name: m, default: 0.05}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
