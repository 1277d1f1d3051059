# expect: tests/specs/bad/model_named_std.yaml:3:8: error: invalid model name 'std': the generated namespace locogen::models::std and the CMake target
# namespace locogen::models::std would hide ::std
model: std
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
