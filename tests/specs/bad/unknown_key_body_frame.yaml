# expect: tests/specs/bad/unknown_key_body_frame.yaml:14:28: error: unknown key 'heading' in body_frame. expected one of: link, position
# body_frame has no heading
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
body_frame: {link: middle, heading: 0}
