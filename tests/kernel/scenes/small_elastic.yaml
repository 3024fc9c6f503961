# A small elastic plate without crack elements: no events.csv, no figures.
description: small elastic plate
geometry:
  domain: {rectangle: {min: [0, 0], max: [0.4 m, 0.2 m]}}
  mesh: {size: 40 mm}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3}
loads:
  - {type: prescribed_velocity, boundary: [left], vx: -0.1 m/s}
time: {steps: 20}
output: {every: 2 us}
