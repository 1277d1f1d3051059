# expect: tests/specs/bad/yaml_unterminated_single_quote.yaml:4:14: error: invalid YAML: quoted string without a closing quote
# the same for single quotes
model: snake
description: 'it''s open
links: []
