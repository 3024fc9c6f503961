# Stability: sliver triangles (aspect ratio 50: 50 mm by 1 mm cells, slivers.msh written by
# make_slivers_msh.py), FDEM (penalty springs on every edge, the long ones too), the bar struck
# at its left end by a velocity pulse that runs along it.
description: sliver triangles of aspect 50
geometry: {file: slivers.msh}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: 0.1}
cracks:
  law: {type: mixed_mode, tensile_strength: 1 GPa, cohesion: 1 GPa, G_I: 1e6 J/m^2, G_II: 1e6 J/m^2}
loads:
  - {type: prescribed_velocity, boundary: [left], vx: 2 m/s, history: {shape: half_sine, duration: 10 us}}
time: {end: 80 us, safety: 0.5}
output: {every: 10 us}
