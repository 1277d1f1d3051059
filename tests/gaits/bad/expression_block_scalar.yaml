# expect: tests/gaits/bad/expression_block_scalar.yaml:4:11: error: in the expression for 'alpha1': unknown name 'y' .variables: t. constant: pi. .at character 9.
gait: expression
shape:
  alpha1: |
    0.5*sin(y)
  alpha2: 0.5*cos(t)
