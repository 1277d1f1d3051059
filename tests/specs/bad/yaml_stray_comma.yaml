# expect: tests/specs/bad/yaml_stray_comma.yaml:3:1: error: invalid YAML: unexpected .,.
# yaml-cpp 0.7 loops forever (allocating) on a stray top-level comma: jbeder/yaml-cpp#1040.
,model: snake
