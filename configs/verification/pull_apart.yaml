# A weak FDEM plate pulled apart at both ends: elements break and are recorded as events. Used
# to show that a run is reproducible on any core count (events.csv identical for --threads 1
# and --threads 2): forces are assembled by colour, without atomics, over fixed chunks.
description: weak plate pulled apart, for the thread-count reproducibility check
geometry:
  domain: {rectangle: {min: [0, 0], max: [1 m, 1 m]}}
  mesh: {size: 12 mm}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: 0.1}
cracks:
  law: {type: mixed_mode, tensile_strength: 1 MPa, cohesion: 3 MPa, friction_angle: 30 deg,
        G_I: 1 J/m^2, G_II: 5 J/m^2, penalty_factor: 10}
loads:
  - {type: prescribed_velocity, boundary: [left], vx: -1 m/s}
  - {type: prescribed_velocity, boundary: [right], vx: 1 m/s}
time: {steps: 200, safety: 0.5}
output: {enabled: false}
post: []
