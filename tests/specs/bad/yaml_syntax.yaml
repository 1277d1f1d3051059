# expect: tests/specs/bad/yaml_syntax.yaml:4:1: error: invalid YAML: end of sequence flow not found
model: snake
links: [{name: front, length: 1}, {name: back, length: 1}
joints: []
