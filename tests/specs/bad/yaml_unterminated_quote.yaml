# expect: tests/specs/bad/yaml_unterminated_quote.yaml:3:8: error: invalid YAML: quoted string without a closing quote
# yaml-cpp 0.7 silently ends an unclosed double-quoted scalar at the end of the file
model: "snake
links: []
