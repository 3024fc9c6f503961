# Rate injection into an uncased hole of a small FDEM plate (crack elements everywhere) until
# it breaks down and the fluid follows the fractures: the cavity grows as elements break, and
# the injected volume must equal the cavity's change plus the fluid's compression.
geometry:
  domain: {rectangle: {min: [-0.3 m, -0.3 m], max: [0.3 m, 0.3 m]}}
  holes: [{name: well, center: [0, 0], radius: 30 mm, size: 4 mm}]
  mesh: {size: 30 mm, near_distance: 0.15 m}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: 0.5}
cracks:
  law: {type: mixed_mode, tensile_strength: 5 MPa, cohesion: 15 MPa, friction_angle: 30 deg,
        G_I: 20 J/m^2, G_II: 100 J/m^2, normal_penalty: 300 GPa, shear_penalty: 300 GPa}
loads:
  - {type: in_situ_stress, xx: -4 MPa, yy: -2 MPa, boundary: [outer]}
  - {type: absorbing_boundary, boundary: [outer]}
fluid: {type: injection, source: well, rate: 0.02 m^2/s, fluid_bulk_modulus: 2.2 GPa,
        history: {shape: table, times: [0, 0.1 ms, 1 ms], values: [0, 1, 1]}}
time: {end: 1.3 ms, safety: 0.5}
output: {enabled: false}
