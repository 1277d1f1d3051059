# expect: tests/specs/bad/body_frame_link_list.yaml:14:20: error: 'link' must be a string, not a list
# a list of links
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
body_frame: {link: [middle]}
