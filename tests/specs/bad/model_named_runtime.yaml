# expect: tests/specs/bad/model_named_runtime.yaml:3:8: error: invalid model name 'runtime': the generated namespace locogen::models::runtime and the CMake
# the CMake target locogen::runtime exists
model: runtime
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
