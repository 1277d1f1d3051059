# expect: tests/gaits/bad/coefficient_second_derivative_overflow.yaml:6:46: error: sin.6. of 'alpha1' is too large: the gait's second derivative .49 times it. would overflow double precision
# found by fuzz_gait_file: 49 * 1e308 made the gait's second derivative inf (the Gait contract is finite or NaN)
gait: fourier
shape:
  alpha1:
    sin: [0.01, 0.01, 0.01, 0.01, 0.01, 0.01,1e308, 0.01, 0.01, 0.01, 00.01, 0.01, 0.01, 8.01, 0.01, 0.01, 0.01, 0.2]
  alpha2: {cos: [0.6]}
