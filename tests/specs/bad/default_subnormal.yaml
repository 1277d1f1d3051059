# expect: tests/specs/bad/default_subnormal.yaml:5:24: error: parameter 'L': default '4.9e-324' is below the normal double range .subnormal.
# a subnormal double (CLN cannot convert it)
model: snake
parameters:
  - {name: L, default: 4.9e-324}
  - {name: m, default: 0.05}
links:
  - {name: front, length: L, wheel: {}}
  - {name: middle, length: L, wheel: {}}
  - {name: back, length: L, wheel: {}}
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
