# A snakeboard whose rear axle is toed by a parameter: two wheels, one momentum component; its
# w1 x w2 has no common factor in the shape (tests/generator/reduced_basis_test.cpp).
model: snakeboard_toed
description: Snakeboard with a toed rear axle (issue 23)
parameters:
  - {name: l, default: 0.4, unit: m, description: half-length of the board (centre to axle)}
  - {name: m, default: 4.0, unit: kg, description: mass of the board}
  - {name: J, default: 0.3, unit: kg m^2, description: inertia of the board about its centre}
  - {name: Jr, default: 0.2, unit: kg m^2, description: inertia of the rotor}
  - {name: Jw, default: 0.05, unit: kg m^2, description: inertia of each wheel assembly about its contact point}
  - {name: toe, default: 0.1, domain: real, unit: rad, description: toe of the rear axle}
links:
  - name: board
    length: 2*l
    mass: m
    inertia: J
    wheels:
      - {position: l, axle_angle: phi, inertia: Jw}
      - {position: -l, axle_angle: -phi + toe, inertia: Jw}
steering:
  - {name: phi, latex: '\phi'}
rotors:
  - {name: psi, latex: '\psi', link: board, position: 0, inertia: Jr}
joints: []
body_frame: {link: board, position: 0}
