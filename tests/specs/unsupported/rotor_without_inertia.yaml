# expect: tests/specs/unsupported/rotor_without_inertia.yaml:22:5: error: the rotor 'psi' has no inertia, so no kinetic energy depends on its angle psi
# a snakeboard whose rotor has no inertia (issue 23: the message named the links)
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
      - {position: l, axle_angle: phi, inertia: Jw}
      - {position: -l, axle_angle: -phi, inertia: Jw}
steering:
  - {name: phi, latex: '\phi'}
rotors:
  - {name: psi, latex: '\psi', link: board, position: 0, inertia: 0}
joints: []
body_frame: {link: board, position: 0}
