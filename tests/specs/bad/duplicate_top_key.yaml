# expect: tests/specs/bad/duplicate_top_key.yaml:4:1: error: duplicate key 'model' in model spec .first at line 3.
# two model keys
model: a
model: b
