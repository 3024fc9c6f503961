# Kirsch (physics.md section 16): an uncased borehole of radius R = 0.1 m drilled into a plate
# under sigma_xx = -30 MPa, sigma_yy = -15 MPa (compression negative). The hole's wall loses its
# traction sigma_0 n over 1 ms (a half-cosine, against a P-wave transit of the plate's half-width
# of 0.55 ms and of R of 27 us), the outer edges carry sigma_0 n for ever and absorb (dashpots
# only: they act on velocity, so the static state is the traction problem's), and the plate comes
# to rest at the static state of a drilled hole: hoop stress at the wall 3 sigma_h - sigma_H
# = -15 MPa on the x axis and 3 sigma_H - sigma_h = -75 MPa on the y axis (tension positive).
# Plain FEM (no crack elements). tests/hydrofrac checks it.
description: Kirsch hoop stress at an excavated borehole
geometry:
  domain: {rectangle: {min: [-2 m, -2 m], max: [2 m, 2 m]}}
  region: rock
  holes:
    - {name: borehole, center: [0, 0], radius: 0.1 m, size: 5 mm}
  mesh: {size: 0.2 m, near_distance: 0.6 m}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: 0.2}
loads:
  - {type: in_situ_stress, xx: -30 MPa, yy: -15 MPa, boundary: [outer], excavated: [borehole],
     excavation_time: 1 ms}
  - {type: absorbing_boundary, boundary: [outer]}
time: {end: 2 ms, safety: 0.5}
output: {every: 0.5 ms, fields: [displacement, stress]}
