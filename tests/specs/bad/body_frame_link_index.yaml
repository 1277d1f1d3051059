# expect: tests/specs/bad/body_frame_link_index.yaml:14:20: error: body_frame link '1' is not a link of the model .links: front, middle, back.
# links are named, not numbered
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: 1}
