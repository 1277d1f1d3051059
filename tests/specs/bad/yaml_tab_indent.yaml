# expect: tests/specs/bad/yaml_tab_indent.yaml:5:2: error: invalid YAML: illegal block entry .a tab indents this line. YAML indentation must use spaces.
# a tab indents a block entry
model: snake
parameters:
	- {name: L, default: 0.16}
