# expect: tests/gaits/bad/expression_unbalanced.yaml:5:20: error: in the expression for 'alpha2': missing '.' to close the '.' at offset 7
gait: expression
shape:
  alpha1: 0.5*sin(t)
  alpha2: 0.5*cos(t
