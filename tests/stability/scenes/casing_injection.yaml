# Stability: a steel casing (E 200 GPa) in soft rock (E 5 GPa, forty times softer), cemented,
# under 10 MPa of in-situ stress, excavated, then pumped: the fluid breaks the rock from the
# perforation. The stiff thin ring sets the step; the soft rock fractures beside it.
description: steel casing against soft rock under injection
geometry:
  domain: {rectangle: {min: [-0.15 m, -0.15 m], max: [0.15 m, 0.15 m]}}
  holes:
    - name: borehole
      center: [0, 0]
      radius: 20 mm
      size: 3 mm
      rings: [{material: steel, thickness: 4 mm}, {material: cement, thickness: 6 mm}]
      perforations: [{direction: 0 deg, length: 50 mm, width: 4 mm}]
  mesh: {size: 40 mm, near_distance: 0.1 m}
materials:
  rock: {type: neo_hookean, E: 5 GPa, nu: 0.25, density: 2300 kg/m^3, damping: 0.1}
  steel: {type: neo_hookean, E: 200 GPa, nu: 0.3, density: 7850 kg/m^3, damping: 0.1}
  cement: {type: neo_hookean, E: 12 GPa, nu: 0.2, density: 1900 kg/m^3, damping: 0.1}
cracks:
  region: [rock]
  law: {type: mixed_mode, tensile_strength: 2 MPa, cohesion: 6 MPa, friction_angle: 30 deg,
        G_I: 10 J/m^2, G_II: 50 J/m^2, penalty_factor: 10}
contact: {type: penalty_contact, normal_penalty: 5 GPa, friction: 0.6}
loads:
  - {type: in_situ_stress, xx: -10 MPa, yy: -8 MPa, excavated: [borehole], excavation_time: 50 us}
  - {type: absorbing_boundary, boundary: [outer]}
fluid:
  type: injection
  source: borehole
  rate: 0.1 m^2/s
  history: {shape: table, times: [0, 60 us, 80 us], values: [0, 0, 1]}
events: {type: crack_break}
time: {end: 0.4 ms, safety: 0.5}
output: {every: 50 us}
post: []
