# A serpenoid-like gait with a phase lag of pi/2 between the joints; expressions may use pi,
# + - * / ^, sin, cos, tan, exp, sqrt and abs.
gait: expression
shape:
  alpha1: '0.7 * sin(t)'
  alpha2: "0.7 * sin(t - pi/2) + 0.05*cos(2*t)^2"
