# The circular gait of the three-link snake, alpha = 0.6 (sin t, cos t), as a Fourier series.
# r_j(t) = a0 + sum_k cos[k-1] cos(k t) + sin[k-1] sin(k t), t in [0, 2 pi)
gait: fourier
shape:
  alpha1: {a0: 0.0, cos: [0.0], sin: [0.6]}
  alpha2: {a0: 0.0, cos: [0.6], sin: [0.0]}
