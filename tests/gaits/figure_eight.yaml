# A figure-eight gait with an offset and a second harmonic, in block style. Keys a0, cos and sin
# are optional (default 0 and empty lists); the two lists may differ in length.
gait: fourier
shape:
  alpha2:
    cos: [0.5]
  alpha1:
    a0: 0.1
    cos: []
    sin:
      - 0
      - 0.4    # sin(2 t)
