# A bar (40 mm x 10 mm) pulled apart across a weak bedding plane at x = 20 mm: crack elements
# everywhere, strong rock (mixed_mode, f_t = 10 MPa) and a weaker Mode I bedding (f_t = 3 MPa).
# The bar must break on the bedding plane only, in Mode I, at a mean stress P/H = 3 MPa
# (tests/fracture/test_scenes.cpp). Its monitor compares the energy the bedding dissipated with G_I
# (docs/accuracy.md).
description: uniaxial tension across a bedding plane
geometry:
  domain: {rectangle: {min: [0, 0], max: [40 mm, 10 mm]}}
  polylines:
    - {name: bedding, points: [20 mm, -1 mm, 20 mm, 11 mm]}
  mesh: {size: 1.25 mm}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: 0.3}
cracks:
  law: {type: mixed_mode, tensile_strength: 10 MPa, cohesion: 30 MPa, G_I: 50 J/m^2, G_II: 200 J/m^2}
  interfaces:
    - {group: bedding, kind: bedding,
       law: {type: mode_I_cohesive, tensile_strength: 3 MPa, G_I: 5 J/m^2, track_work: true}}
loads:
  - {type: fixed, boundary: [left], y: false}
  - {type: prescribed_velocity, boundary: [right], vx: 0.02 m/s, history: {shape: ramp, rise: 20 us}}
monitors:
  # The work the bedding's tractions did on its broken elements per unit length, against G_I
  # (plus the pre-peak energy 2/3 f_t o_p, o_p = 2 h f_t / p_n: the error falls with h).
  - {type: fracture_energy_probe, law: bedding, expected: 5 J/m^2}
time: {end: 0.4 ms, safety: 0.5}
output: {every: 0.02 ms, fields: [displacement, damage, broken, mode]}
