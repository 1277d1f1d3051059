# expect: tests/specs/unsupported/steered_wheels_without_inertia.yaml:20:5: error: the steering variable 'phi' turns only wheels without inertia
# a snakeboard whose steered wheels have no inertia (issue 23)
model: snakeboard
description: Snakeboard, a board on two steered axles with a rotor (mixed system)
parameters:
  - {name: l, default: 0.4, unit: m, description: half-length of the board (centre to axle)}
  - {name: m, default: 4.0, unit: kg, description: mass of the board}
  - {name: J, default: 0.3, unit: kg m^2, description: inertia of the board about its centre}
  - {name: Jr, default: 0.2, unit: kg m^2, description: inertia of the rotor}
  - {name: Jw, default: 0.05, unit: kg m^2, description: inertia of each wheel assembly about its contact point}
links:
  - name: board
    length: 2*l
    mass: m
    inertia: J
    wheels:
      - {position: l, axle_angle: phi}
      - {position: -l, axle_angle: -phi}
steering:
  - {name: phi, latex: '\phi'}
rotors:
  - {name: psi, latex: '\psi', link: board, position: 0, inertia: Jr}
joints: []
body_frame: {link: board, position: 0}
