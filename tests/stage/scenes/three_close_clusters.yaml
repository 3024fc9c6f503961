# Three clusters 1 m apart, closer than the half-length their fractures reach (about 2 m):
# the outer ones shadow the middle one, which takes the least fluid and grows the shortest
# fracture (tests/stage). Otherwise as two_clusters_breakdown.yaml, pumped for 80 ms.
description: "Three clusters 1 m apart pumped past breakdown: the stress shadow"
geometry:
  domain: {rectangle: {min: [-6 m, -5 m], max: [6 m, 5 m]}}
  region: rock
  wells:
    - name: well
      path: [[-4 m, 0], [4 m, 0]]
      size: 0.2 m
      clusters:
        - {name: west, at: -1 m, perforations: 16, diameter: 12 mm, length: 1.2 m}
        - {name: middle, at: 0 m, perforations: 16, diameter: 12 mm, length: 1.2 m}
        - {name: east, at: 1 m, perforations: 16, diameter: 12 mm, length: 1.2 m}
  mesh: {size: 0.5 m, near_distance: 1 m}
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
  rate: 0.3 m^2/s
  height: 2 m
  viscosity: 1 mPa s
  min_aperture: 0.2 mm
events: {type: crack_break}
time: {end: 80 ms, safety: 0.5}
output: {enabled: false}
