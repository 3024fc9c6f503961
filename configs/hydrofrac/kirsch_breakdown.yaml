# Breakdown of the Kirsch borehole (configs/verification/kirsch.yaml: R = 0.1 m, sigma_H = 30 MPa
# along x, sigma_h = 15 MPa along y) under slow pressurisation, against Hubbert and Willis'
# p_b = 3 sigma_h - sigma_H + f_t (physics.md section 16): crack elements in the rock near the
# hole (the same mixed-mode law as the seed's scenes, f_t = 6 MPa), the hole excavated over 1 ms,
# then water pumped in from 1 ms at a rate that raises the pressure by about 15 MPa per ms.
# docs/hydrofrac.md compares and explains. `--set cracks.law.tensile_strength=...` varies f_t.
description: Breakdown of an uncased borehole under slow pressurisation
geometry:
  domain: {rectangle: {min: [-2 m, -2 m], max: [2 m, 2 m]}}
  region: rock
  holes:
    - {name: borehole, center: [0, 0], radius: 0.1 m, size: 5 mm}
  mesh: {size: 0.2 m, near_distance: 0.6 m}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: 0.2}
cracks:
  law: {type: mixed_mode, tensile_strength: 6 MPa, cohesion: 20 MPa, friction_angle: 30 deg,
        G_I: 30 J/m^2, G_II: 150 J/m^2, penalty_factor: 10}
loads:
  - {type: in_situ_stress, xx: -30 MPa, yy: -15 MPa, boundary: [outer], excavated: [borehole],
     excavation_time: 1 ms}
  - {type: absorbing_boundary, boundary: [outer]}
fluid:
  type: injection
  source: borehole
  rate: 0.25 m^2/s
  history: {shape: table, times: [0, 1 ms, 1.1 ms], values: [0, 0, 1]}
  fill: at_pumping   # the well open while it is excavated: the pump starts from zero pressure
time: {end: 3.2 ms, safety: 0.5}
output: {every: 0.1 ms, fields: [sigma_1, damage, broken, mode, wet, fluid_pressure]}
