# expect: tests/gaits/bad/expression_empty.yaml:4:12: error: in the expression for 'alpha1': empty expression
gait: expression
shape:
  alpha1: ""
  alpha2: 0.5*cos(t)
