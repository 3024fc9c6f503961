# Brazilian test: a rock disc (D = 50 mm) squeezed between two loading arcs of 12 degrees splits
# along the loaded diameter when the tensile stress at its centre, 2P/(pi D t), reaches the
# tensile strength. Crack elements everywhere (FDEM), mixed-mode law.
#   crackle run configs/brazilian_disc.yaml    -> out/brazilian_disc/summary.json (broken > 0)
# The mesh comes from brazilian_disc.geo, with the loaded diameter embedded: element edges
# follow it, so the split can run straight (an unstructured mesh alone zigzags and reads some
# 30 % stronger). Regenerate: gmsh -2 -format msh41 brazilian_disc.geo -o brazilian_disc.msh
description: Brazilian disc splitting under diametral compression
geometry:
  file: brazilian_disc.msh   # physical surface rock; curves top, bottom (loading arcs), rim
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: 0.3}
cracks:
  law: {type: mixed_mode, tensile_strength: 5 MPa, cohesion: 15 MPa, friction_angle: 30 deg,
        G_I: 10 J/m^2, G_II: 50 J/m^2, penalty_factor: 10}
loads:
  # Displacement-controlled platens: the arcs approach each other at 0.1 m/s in all, the
  # speed ramped over 20 us; slow against the disc's transit time (D/c_p ~ 14 us).
  - {type: prescribed_velocity, boundary: [top], vy: -0.05 m/s, history: {shape: ramp, rise: 20 us}}
  - {type: prescribed_velocity, boundary: [bottom], vy: 0.05 m/s, history: {shape: ramp, rise: 20 us}}
time: {end: 0.7 ms, safety: 0.5}
output: {every: 0.02 ms, fields: [displacement, damage, broken, mode]}
