# A three-link snake with unequal links, wheels off the link centres (one of them lateral) and
# toed-in axles on the outer links; the body frame sits on the front link, ahead of its centre.
model: offset_wheel_snake
description: Unequal links, offset wheels with toed axles, body frame on the front link
parameters:
  - {name: l1, default: 0.12, unit: m, description: front link length}
  - {name: l2, default: 0.18, unit: m, description: middle link length}
  - {name: l3, default: 0.15, unit: m, description: back link length}
  - {name: d1, default: 0.02, unit: m, description: front wheel offset towards the head}
  - {name: d3, default: 0.03, unit: m, description: back wheel offset towards the tail}
  - {name: w2, default: 0.01, unit: m, domain: real, description: lateral offset of the middle wheel}
  - {name: beta, default: 0.2, unit: rad, domain: real, description: toe angle of the outer axles}
  - {name: m1, default: 0.04, unit: kg}
  - {name: m2, default: 0.06, unit: kg}
  - {name: m3, default: 0.05, unit: kg}
  - {name: J1, default: 0.00005, unit: kg m^2}
  - {name: J2, default: 0.00016, unit: kg m^2}
  - {name: J3, default: 0.0001, unit: kg m^2}
links:
  - name: front
    length: l1
    mass: m1
    inertia: J1
    wheel: {position: d1, axle_angle: beta}
  - name: middle
    length: l2
    mass: m2
    inertia: J2
    com: 0.01
    wheel: {lateral: w2}
  - name: back
    length: l3
    mass: m3
    inertia: J3
    wheel: {position: -d3, axle_angle: -beta}
joints:
  - {name: a1, sign: 1, latex: 'a_{1}'}
  - {name: a2, sign: -1, latex: 'a_{2}'}   # opposite convention: a2 = phi_back - phi_middle
body_frame: {link: front, position: l1/4}
