# A small weak plate pulled apart, with contact between the faces of the crack elements that
# break: contact's stable step comes from the faces that exist, so the automatic step shrinks as
# elements break (tests/contact/test_scene.cpp).
description: small weak plate pulled apart, with contact
geometry:
  domain: {rectangle: {min: [0, 0], max: [0.4 m, 0.2 m]}}
  mesh: {size: 20 mm}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: 0.1}
cracks:
  law: {type: mixed_mode, tensile_strength: 1 MPa, cohesion: 3 MPa, friction_angle: 30 deg,
        G_I: 1 J/m^2, G_II: 5 J/m^2, penalty_factor: 10}
contact: {type: penalty_contact, friction: 0.6}
loads:
  - {type: prescribed_velocity, boundary: [left], vx: -1 m/s}
  - {type: prescribed_velocity, boundary: [right], vx: 1 m/s}
time: {steps: 300, safety: 0.5}
output: {enabled: false}
