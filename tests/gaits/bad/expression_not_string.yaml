# expect: tests/gaits/bad/expression_not_string.yaml:4:11: error: the expression for 'alpha1' must be a string, not a map
gait: expression
shape:
  alpha1: {sin: [0.6]}
  alpha2: 0.5*cos(t)
