# expect: tests/gaits/bad/invalid_yaml.yaml:4:21: error: invalid YAML: illegal flow end
gait: fourier
shape:
  alpha1: {sin: [0.6}
  alpha2: {cos: [0.6]}
