# Stability: a hole in an FDEM plate pressurised to ten times the rock's tensile strength
# (50 MPa against f_t = 5 MPa, under 2-4 MPa of in-situ stress): the fluid breaks the rock and
# follows the fractures it opens.
description: injection at ten times the tensile strength
geometry:
  domain: {rectangle: {min: [-0.2 m, -0.2 m], max: [0.2 m, 0.2 m]}}
  holes: [{name: well, center: [0, 0], radius: 20 mm, size: 4 mm}]
  mesh: {size: 30 mm, near_distance: 0.1 m}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: 0.2}
cracks:
  law: {type: mixed_mode, tensile_strength: 5 MPa, cohesion: 15 MPa, friction_angle: 30 deg,
        G_I: 20 J/m^2, G_II: 100 J/m^2, penalty_factor: 10}
contact: {type: penalty_contact, friction: 0.6}
loads:
  - {type: in_situ_stress, xx: -4 MPa, yy: -2 MPa, boundary: [outer]}
  - {type: absorbing_boundary, boundary: [outer]}
fluid: {type: injection, source: well, pressure: 50 MPa, history: {shape: ramp, rise: 20 us}}
events: {type: crack_break}
time: {end: 0.15 ms, safety: 0.5}
output: {every: 25 us}
post: []
