# The default scene: a pressure pulse in a borehole sends a wave through a pre-stressed rock
# plate. No cracks yet: bulk triangles, in-situ stress, absorbing outer boundary.
#   crackle run configs/default.yaml            -> out/default/{summary.json,results.h5,results.xdmf}
description: Ricker pressure pulse in a borehole, pre-stressed plate, absorbing boundary
geometry:
  domain: {rectangle: {min: [-2 m, -2 m], max: [2 m, 2 m]}}
  region: rock
  holes:
    - {name: borehole, center: [0, 0], radius: 0.1 m, size: 15 mm}
  mesh: {size: 60 mm, near_distance: 1 m}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: 0.05}
loads:
  # sigma_0 in every triangle, and sigma_0 n on every free edge: the initial state is at rest.
  - {type: in_situ_stress, xx: -25 MPa, yy: -15 MPa}
  - {type: absorbing_boundary, boundary: [outer]}
  - {type: boundary_traction, boundary: [borehole], pressure: 10 MPa,
     history: {shape: ricker, frequency: 5 kHz}}
time: {end: 1.2 ms, safety: 0.5}
output: {every: 0.05 ms}
