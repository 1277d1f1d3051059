# expect: tests/gaits/bad/coefficient_nan.yaml:5:16: error: a0 of 'alpha2' must be a finite number, got '.NaN'
gait: fourier
shape:
  alpha1: {sin: [0.6]}
  alpha2: {a0: .NaN, cos: [0.6]}
