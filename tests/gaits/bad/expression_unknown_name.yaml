# expect: tests/gaits/bad/expression_unknown_name.yaml:4:20: error: in the expression for 'alpha1': unknown name 'x' .variables: t. constant: pi.
gait: expression
shape:
  alpha1: "0.5*sin(x)"
  alpha2: 0.5*cos(t)
