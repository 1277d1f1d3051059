# expect: tests/gaits/bad/expression_single_quoted.yaml:5:16: error: in the expression for 'alpha2': expected an operator or the end of the expression, found 't'
gait: expression
shape:
  alpha1: '0.5*sin(t)'
  alpha2: '0.5 t'
