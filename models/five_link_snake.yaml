# A five-link chain with wheels on links 1, 3 and 5 only (links 2 and 4 ride free), body frame
# at the centre of the middle link: four shape variables.
model: five_link_snake
description: Five links, wheels on links 1, 3 and 5, body frame on the middle link
parameters:
  - {name: L, default: 0.1, unit: m, description: length of the wheeled links}
  - {name: l, default: 0.06, unit: m, description: length of the free links}
  - {name: m, default: 0.05, unit: kg, description: mass of each wheeled link}
  - {name: mf, default: 0.02, unit: kg, description: mass of each free link}
  - {name: J, default: 0.00004, unit: kg m^2, description: inertia of each wheeled link}
  - {name: Jf, default: 0.000006, unit: kg m^2, description: inertia of each free link}
links:
  - {name: head, length: L, mass: m, inertia: J, wheel: {}}
  - {name: neck, length: l, mass: mf, inertia: Jf}
  - {name: body, length: L, mass: m, inertia: J, wheel: {}}
  - {name: hip, length: l, mass: mf, inertia: Jf}
  - {name: tail, length: L, mass: m, inertia: J, wheel: {}}
joints:
  - {name: q1}
  - {name: q2}
  - {name: q3}
  - {name: q4}
body_frame: {link: body}
