# Limited entry (docs/multicluster.md): five_clusters.yaml with ten 12 mm perforations a
# cluster instead of sixteen, a perforation friction of 24 MPa at an even split (against 9.5
# MPa): the friction outweighs the clusters' differences and evens the split.
description: "Limited entry: five clusters 3 m apart, ten perforations each: flow split, stress shadow, each cluster's events"
geometry:
  domain: {rectangle: {min: [-25 m, -20 m], max: [25 m, 20 m]}}
  region: rock
  wells:
    - name: well
      path: [[-20 m, 0], [20 m, 0]]
      size: 0.1 m
      clusters:
        - {name: c1, at: -6 m, perforations: 10, diameter: 12 mm, length: 1.2 m}
        - {name: c2, at: -3 m, perforations: 10, diameter: 12 mm, length: 1.2 m}
        - {name: c3, at: 0 m, perforations: 10, diameter: 12 mm, length: 1.2 m}
        - {name: c4, at: 3 m, perforations: 10, diameter: 12 mm, length: 1.2 m}
        - {name: c5, at: 6 m, perforations: 10, diameter: 12 mm, length: 1.2 m}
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
  rate: 0.1667 m^2/s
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
