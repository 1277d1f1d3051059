# expect: tests/specs/bad/yaml_complex_key.yaml:3:3: error: keys in model spec must be names, not a list
# a list as a map key
? [model, links]
: snake
