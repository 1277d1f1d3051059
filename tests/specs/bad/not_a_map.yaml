# expect: tests/specs/bad/not_a_map.yaml:2:1: error: the spec must be a map with keys model, links, joints and body_frame, not a list
- model: snake
- links: []
