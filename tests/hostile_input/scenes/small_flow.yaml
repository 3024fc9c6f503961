# A small KGD-like plate (a few hundred triangles): a pre-existing notch, the fluid source, and a
# weak bedding path ahead of it. The hostile-input cases change one key of it with --set.
geometry:
  domain: {rectangle: {min: [-0.1 m, -0.1 m], max: [0.1 m, 0.1 m]}}
  region: rock
  polylines:
    - {name: notch, points: [-10 mm, 0, 10 mm, 0], size: 5 mm}
    - {name: path, points: [-50 mm, 0, 50 mm, 0], size: 5 mm}
  mesh: {size: 25 mm, near_distance: 30 mm}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: 0.1}
cracks:
  bulk: false
  interfaces:
    - {group: notch, kind: pre_existing, aperture: 0.2 mm}
    - {group: path, kind: bedding, law: {type: mode_I_cohesive, tensile_strength: 14 MPa, G_I: 50 J/m^2}}
loads:
  - {type: absorbing_boundary, boundary: [outer]}
fluid: {type: fracture_flow, source: notch, rate: 1e-3 m^2/s, viscosity: 1 mPa s, fluid_bulk_modulus: 2.2 GPa}
time: {end: 0.1 ms, safety: 0.5}
output: {enabled: false}
post: []
