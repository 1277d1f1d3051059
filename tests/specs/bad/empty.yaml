# expect: tests/specs/bad/empty.yaml:1:1: error: the spec is empty
# nothing but comments
