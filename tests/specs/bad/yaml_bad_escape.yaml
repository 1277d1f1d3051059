# expect: tests/specs/bad/yaml_bad_escape.yaml:3:13: error: invalid YAML: unknown escape character: q
# an unknown escape in a double-quoted string
model: "sn\qake"
