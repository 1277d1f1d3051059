# expect: tests/specs/bad/yaml_scalar_root.yaml:3:1: error: the spec must be a map with keys model, links, joints and body_frame, not a scalar
# a plain scalar document
hello
