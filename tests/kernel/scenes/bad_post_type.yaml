# An unknown post-processor type: found by `check`, and by `run` before the first step.
geometry:
  domain: {rectangle: {min: [0, 0], max: [0.4 m, 0.2 m]}}
  mesh: {size: 40 mm}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3}
cracks:
  law: {type: mixed_mode, tensile_strength: 1 MPa, cohesion: 3 MPa, friction_angle: 30 deg,
        G_I: 1 J/m^2, G_II: 5 J/m^2}
time: {steps: 10}
post:
  - {name: b, type: b_valeu}
