# Stability: a mesh graded 1:100 from a borehole (0.5 mm elements on the hole's surface, 50 mm
# away from it) whose wall is pressurised suddenly: the pressure wave runs from the smallest
# elements into ones a hundred times larger without growing.
description: mesh graded 1:100 from a pressurised borehole
geometry:
  domain: {rectangle: {min: [-0.5 m, -0.5 m], max: [0.5 m, 0.5 m]}}
  holes: [{name: borehole, center: [0, 0], radius: 5 mm, size: 0.5 mm}]
  mesh: {size: 50 mm, near_distance: 0.3 m}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: 0.1}
loads:
  - {type: boundary_traction, boundary: [borehole], pressure: 20 MPa, history: {shape: ramp, rise: 2 us}}
  - {type: absorbing_boundary, boundary: [outer]}
time: {end: 40 us, safety: 0.5}
output: {every: 10 us}
