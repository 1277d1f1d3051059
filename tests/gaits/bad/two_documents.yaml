# expect: tests/gaits/bad/two_documents.yaml:6:1: error: the gait file must be a single YAML document
gait: fourier
shape:
  alpha1: {sin: [0.6]}
  alpha2: {cos: [0.6]}
---
gait: fourier
