# expect: tests/specs/unsupported/two_links_two_wheels.yaml:6:1: error: the model has 2 wheels, i.e. 2 no-slip constraints on SE.2. x 1 shape variable. fewer
# two links: at most two wheels
model: s
parameters:
  - {name: L, default: 0.16}
links:
  - {name: a, length: L, wheel: {}}
  - {name: b, length: L, wheel: {}}
joints:
  - {name: r1}
body_frame: {link: a}
