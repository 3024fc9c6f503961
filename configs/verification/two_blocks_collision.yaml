# Two blocks, cut apart by a vertical pre-existing fracture that is open by 0.5 mm: the left one
# moves right at 2 m/s. The gap closes at t = aperture / v = 0.25 ms, and the blocks collide
# through penalty contact; the compression waves cross each block and part them again. Nothing
# outside acts on them: momentum is conserved, and past the aperture the faces overlap by less
# than 1 % of the element size (tests/contact/test_scene.cpp).
description: two blocks colliding through contact across an open fracture
geometry:
  domain: {rectangle: {min: [0, 0], max: [200 mm, 100 mm]}}
  polylines: [{name: joint, points: [100 mm, -1 m, 100 mm, 1 m]}]
  mesh: {size: 10 mm}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: 0.1}
cracks:
  # Intact rock far too strong to break: the blocks meet only across the joint.
  law: {type: mixed_mode, tensile_strength: 1 GPa, cohesion: 1 GPa, friction_angle: 30 deg,
        G_I: 1e6 J/m^2, G_II: 1e6 J/m^2}
  interfaces: [{group: joint, kind: pre_existing, aperture: 0.5 mm}]
contact: {type: penalty_contact, friction: 0.6}
loads:
  - {type: initial_velocity, vx: 2 m/s, max: [100 mm, 1 m]}
time: {end: 0.45 ms, safety: 0.5}
output: {enabled: false}
