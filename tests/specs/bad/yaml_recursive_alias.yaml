# expect: tests/specs/bad/yaml_recursive_alias.yaml:7:8: error: each entry of 'links' must be a map, not a list
# an alias to the list that contains it
model: snake
parameters:
  - {name: L, default: 0.16, unit: m}
  - {name: m, default: 0.05, unit: kg}
links: &chain [*chain, *chain, *chain]
joints:
  - {name: alpha1}
  - {name: alpha2}
body_frame: {link: middle}
