# A block pressed on a pre-existing fracture (a horizontal fault at y = 0) by sigma_n = 1 MPa,
# then sheared on its top face to 1.2 sigma_n tan(phi): it sticks until the shear reaches
# sigma_n tan(phi) and then slides, resisted by exactly that shear stress. phi = 30 deg.
description: block sliding on a pre-existing fracture under constant normal stress
geometry:
  domain: {rectangle: {min: [0, -25 mm], max: [100 mm, 12.5 mm]}}
  polylines: [{name: fault, points: [-1 m, 0, 1 m, 0]}]
  mesh: {size: 6.25 mm}
materials:
  rock: {type: neo_hookean, E: 10 GPa, nu: 0.25, density: 2500 kg/m^3, damping: 0.2}
cracks:
  # Intact rock far too strong to break: only the fault moves.
  law: {type: mixed_mode, tensile_strength: 1 GPa, cohesion: 1 GPa, friction_angle: 30 deg,
        G_I: 1e6 J/m^2, G_II: 1e6 J/m^2}
  interfaces: [{group: fault, kind: pre_existing}]
contact: {type: penalty_contact, friction: 0.5773502692, normal_penalty: 100 GPa}
loads:
  - {type: fixed, boundary: [bottom]}
  - {type: boundary_traction, boundary: [top], ty: -1 MPa, history: {shape: ramp, rise: 0.2 ms}}
  # 1.2 sigma_n tan(phi) = 0.69282 MPa, ramped over 0.4-0.8 ms.
  - {type: boundary_traction, boundary: [top], tx: 0.6928203230 MPa,
     history: {shape: ramp, start: 0.4 ms, rise: 0.4 ms}}
time: {end: 5 ms, safety: 0.5}
output: {enabled: false}
