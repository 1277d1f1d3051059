# expect: tests/specs/bad/yaml_only_document_marker.yaml:4:1: error: the spec must be a map with keys model, links, joints and body_frame, not null
# a document with nothing in it
---
