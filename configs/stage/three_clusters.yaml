# A horizontal-well stage in plan view (docs/multicluster.md): three perforation clusters 10 m
# apart pumped together; one wellbore pressure, each cluster's share set by its perforation
# friction and by what its fracture takes. sigma_Hmax (y) 25 MPa, sigma_hmin (x) 20 MPa: the
# fractures grow along y, perpendicular to the well. Sixteen 12 mm perforations a cluster: a
# friction of 9.5 MPa at an even split. The rock's strength and fracture energies are field-scale
# (f_t 2 MPa, G_I 300 J/m^2), the mesh 0.4 m (0.1 m along the notches): why, and what the mesh
# does to breakdown, in docs/multicluster.md. The pumping is faster and the height lower than a
# field stage's (per cluster 1/30 m^2/s over 6 m, 0.2 m^3/s; a field cluster takes about a quarter
# of that over tens of metres) so that breakdown and growth fit in 0.8 s of pumping: the
# perforation friction, which goes with the rate times the height, is a field stage's.
description: "Stage of three clusters 10 m apart: flow split, stress shadow, each cluster's events"
geometry:
  domain: {rectangle: {min: [-25 m, -20 m], max: [25 m, 20 m]}}
  region: rock
  wells:
    - name: well
      path: [[-20 m, 0], [20 m, 0]]
      size: 0.1 m
      clusters:
        - {name: c1, at: -10 m, perforations: 16, diameter: 12 mm, length: 1.2 m}
        - {name: c2, at: 0 m, perforations: 16, diameter: 12 mm, length: 1.2 m}
        - {name: c3, at: 10 m, perforations: 16, diameter: 12 mm, length: 1.2 m}
  mesh: {size: 0.4 m, near_distance: 1 m}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: 0.1}
cracks:
  law: {type: mixed_mode, tensile_strength: 2 MPa, cohesion: 8 MPa, friction_angle: 30 deg,
        G_I: 300 J/m^2, G_II: 1500 J/m^2, penalty_factor: 10}
contact: {type: penalty_contact, normal_penalty: 30 GPa, friction: 0.6}
loads:
  - {type: in_situ_stress, xx: -20 MPa, yy: -25 MPa, boundary: [outer]}
  - {type: absorbing_boundary, boundary: [outer]}
fluid:
  type: fracture_flow
  source: well
  rate: 0.1 m^2/s
  height: 6 m
  perforation: {discharge_coefficient: 0.8, fluid_density: 1000 kg/m^3}
  viscosity: 1 mPa s
  min_aperture: 0.2 mm
  G_I: 300 J/m^2
events: {type: crack_break}
time: {end: 0.8 s, safety: 0.5}
output: {every: 50 ms, fields: [displacement, sigma_1, damage, broken, mode, wet, fluid_pressure]}
post:
  - {name: b_stage, type: b_value, events: raw}
  - {name: map, type: fracture_map_figure, events: raw, title: "Stage events over sigma_1 (size ~ log energy)"}
