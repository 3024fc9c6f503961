# A plate under an in-situ stress that varies linearly and needs no body force (sigma_xx growing
# along x, sigma_xy falling along y): in equilibrium from the start, so nothing moves
# (tests/hydrofrac/test_linear_stress.cpp). No crack elements, so the penalty springs' own
# compression does not move the nodes either.
description: "A plate under a linearly varying in-situ stress: at rest"
geometry:
  domain: {rectangle: {min: [-1 m, -1 m], max: [1 m, 1 m]}}
  mesh: {size: 0.1 m}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3}
loads:
  - {type: in_situ_stress, xx: -20 MPa, yy: -25 MPa, xy: 1 MPa, gradient_xx: [4 MPa/m, 0],
     gradient_xy: [0, -4 MPa/m], origin: [0.5 m, 0], boundary: [outer]}
time: {steps: 1000}
output: {enabled: false}
