# The Brazilian test of configs/brazilian_disc.yaml built from the native geometry (a disc, two
# loading arcs of 12 degrees, the loaded diameter embedded as a polyline), so that a sweep can
# vary the element size: the monitor compares 2P/(pi D t) at peak load with f_t = 5 MPa
# (docs/accuracy.md).
#   crackle run configs/verification/brazilian_disc.yaml
#   crackle sweep configs/sweeps/brazilian_h.yaml
description: Brazilian disc splitting; indirect tensile strength against f_t
geometry:
  domain:
    disc:
      radius: 25 mm
      arcs: [{name: top, from: 84 deg, to: 96 deg}, {name: bottom, from: 264 deg, to: 276 deg}]
  polylines: [{name: diameter, points: [0, -30 mm, 0, 30 mm]}]
  mesh: {size: 1.4 mm}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: 0.3}
cracks:
  law: {type: mixed_mode, tensile_strength: 5 MPa, cohesion: 15 MPa, friction_angle: 30 deg,
        G_I: 10 J/m^2, G_II: 50 J/m^2, penalty_factor: 10}
loads:
  - {type: prescribed_velocity, boundary: [top], vy: -0.05 m/s, history: {shape: ramp, rise: 20 us}}
  - {type: prescribed_velocity, boundary: [bottom], vy: 0.05 m/s, history: {shape: ramp, rise: 20 us}}
monitors:
  - {type: brazilian_strength_probe, arcs: [top, bottom], diameter: 50 mm, tensile_strength: 5 MPa}
time: {end: 0.7 ms, safety: 0.5}
output: {enabled: false}
post: []
