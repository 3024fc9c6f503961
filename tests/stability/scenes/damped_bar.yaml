# Stability: a small FDEM bar pulled apart at both ends until it breaks, run for each damping
# ratio of the range (tests/stability/CMakeLists.txt sets materials.rock.damping from 0 to
# 1000): the automatic step follows the viscous limit.
description: pulled FDEM bar, damping over its range
geometry:
  domain: {rectangle: {min: [0, 0], max: [0.2 m, 0.05 m]}}
  mesh: {size: 12 mm}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: 0}
cracks:
  law: {type: mixed_mode, tensile_strength: 2 MPa, cohesion: 6 MPa, friction_angle: 30 deg,
        G_I: 5 J/m^2, G_II: 25 J/m^2, penalty_factor: 10}
loads:
  - {type: prescribed_velocity, boundary: [left], vx: -0.5 m/s}
  - {type: prescribed_velocity, boundary: [right], vx: 0.5 m/s}
events: {type: crack_break}
time: {end: 60 us, safety: 0.5}
output: {every: 10 us}
post: []
