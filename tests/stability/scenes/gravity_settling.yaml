# Stability: a block cut by two sets of pre-existing fractures into fragments, on a fixed base,
# under gravity (accelerated 1000 times, so that it settles in a short run): the fragments
# press on each other through contact and come to rest.
description: fragmented block settling under gravity with contact
geometry:
  domain: {rectangle: {min: [0, 0], max: [0.1 m, 0.1 m]}}
  fracture_sets:
    - {name: set_a, orientation: 0 deg, spacing: 30 mm, length: 0.3 m, gap: 1 mm}
    - {name: set_b, orientation: 90 deg, spacing: 30 mm, length: 0.3 m, gap: 1 mm}
  mesh: {size: 8 mm}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: 0.5}
cracks:
  law: {type: mixed_mode, tensile_strength: 1 GPa, cohesion: 1 GPa, G_I: 1e6 J/m^2, G_II: 1e6 J/m^2}
  interfaces: [{group: set_a, kind: pre_existing}, {group: set_b, kind: pre_existing}]
contact: {type: penalty_contact, friction: 0.6}
loads:
  - {type: gravity, g: [0, -9810]}
  - {type: fixed, boundary: [bottom]}
time: {end: 0.15 ms, safety: 0.5}
output: {every: 50 us}
