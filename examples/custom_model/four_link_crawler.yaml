# A four-link crawler: wheels on links 1, 2 and 4 (link 3 rides free), the front wheel off-centre
# with a slight toe, body frame at the centre of link 2.
model: four_link_crawler
description: Four-link crawler with a free third link
parameters:
  - {name: a, default: 0.1, unit: m, description: length of links 1 and 2}
  - {name: b, default: 0.08, unit: m, description: length of links 3 and 4}
  - {name: ecc, default: 0.015, unit: m, description: front wheel offset}
  - {name: toe, default: 0.05, unit: rad, domain: real, description: front wheel toe angle}
links:
  - {name: l1, length: a, wheel: {position: ecc, axle_angle: toe}}
  - {name: l2, length: a, wheel: {}}
  - {name: l3, length: b}
  - {name: l4, length: b, wheel: {}}
joints:
  - {name: q1}
  - {name: q2}
  - {name: q3}
body_frame: {link: l2}
