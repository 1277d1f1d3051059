# expect: tests/gaits/bad/coefficient_infinite.yaml:4:23: error: sin.1. of 'alpha1' must be a finite number, got '.inf'
gait: fourier
shape:
  alpha1: {sin: [0.6, .inf]}
  alpha2: {cos: [0.6]}
