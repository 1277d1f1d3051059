# Offset wheels, parameter domains, centres of mass and a shifted body frame.
model: offset_wheels
description: three links with laterally offset, turned wheels
parameters:
  - name: L
    default: 0.16
    unit: m
  - name: d
    default: 0.02
    unit: m
    domain: nonnegative
    description: lateral wheel offset
  - name: beta
    default: 0.1
    unit: rad
    domain: real
    latex: '\beta_w'
  - {name: m, default: 0.05, unit: kg}
links:
  - name: front
    length: L
    mass: m
    inertia: m*L^2/12
    com: L/10
    wheel:
      position: L/4
      lateral: d
      axle_angle: beta
  - name: middle
    length: 1.5*L
    mass: 1.5*m
    inertia: 1.5*m*(1.5*L)^2/12
    wheel: {lateral: -d}
  - name: back
    length: L
    mass: m
    wheel:
      position: -L/4
      axle_angle: -beta + pi/36
joints:
  - name: alpha1
    latex: '\alpha_1'
  - name: alpha2
    sign: -1
body_frame:
  link: middle
  position: -L/8
