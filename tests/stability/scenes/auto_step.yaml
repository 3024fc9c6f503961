# Stability: the automatic step at safety 1.0 (the stable limit itself) for 10^5 steps, on a
# tiny undamped FDEM mesh (penalty springs between every pair of triangles) of which the left
# half is sent right at 1 m/s: every mode is excited and nothing takes energy out.
description: automatic step at safety 1.0 for 1e5 steps
geometry:
  domain: {rectangle: {min: [0, 0], max: [20 mm, 20 mm]}}
  mesh: {size: 8 mm}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3}
cracks:
  law: {type: mixed_mode, tensile_strength: 1 GPa, cohesion: 1 GPa, G_I: 1e6 J/m^2, G_II: 1e6 J/m^2}
loads:
  - {type: initial_velocity, vx: 1 m/s, max: [10 mm, 1 m]}
time: {steps: 100000, safety: 1.0}
output: {every: 1 ms}
