# The same circular gait as circle_fourier.yaml, as expressions in t.
gait: expression
shape:
  alpha1: "0.6*sin(t)"
  alpha2: 0.6*cos(t)
