# expect: tests/specs/bad/yaml_not_utf8.yaml:4:18: error: the spec is not valid UTF-8 .byte 0xe1.
# Latin-1 bytes, not UTF-8
model: snake
description: Lipták et al.
