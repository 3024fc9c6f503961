# Two clusters 16 m apart, far enough not to interact much, under different in-situ stresses:
# sigma_xx (the closure stress of fractures along y) grows by 0.25 MPa/m along x, so the west
# notch opens against 22 MPa and the east one against 18 MPa (sigma_xy falls along y to keep
# the stress in equilibrium without a body force). 20 ms of pumping, before breakdown: the
# split follows the inlet pressures through the perforation friction (tests/stage).
description: "Two clusters far apart under different closure stresses, 20 ms of pumping"
geometry:
  domain: {rectangle: {min: [-14 m, -5 m], max: [14 m, 5 m]}}
  region: rock
  wells:
    - name: well
      path: [[-10 m, 0], [10 m, 0]]
      size: 0.2 m
      clusters:
        - {name: west, at: -8 m, perforations: 16, diameter: 12 mm, length: 1.2 m}
        - {name: east, at: 8 m, perforations: 16, diameter: 12 mm, length: 1.2 m}
  mesh: {size: 0.5 m, near_distance: 1 m}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: 0.1}
cracks:
  law: {type: mixed_mode, tensile_strength: 2 MPa, cohesion: 8 MPa, friction_angle: 30 deg,
        G_I: 300 J/m^2, G_II: 1500 J/m^2, penalty_factor: 10}
contact: {type: penalty_contact, normal_penalty: 30 GPa, friction: 0.6}
loads:
  - {type: in_situ_stress, xx: -20 MPa, yy: -25 MPa, gradient_xx: [0.25 MPa/m, 0], gradient_xy: [0, -0.25 MPa/m],
     boundary: [outer]}
  - {type: absorbing_boundary, boundary: [outer]}
fluid:
  type: fracture_flow
  source: well
  rate: 0.02 m^2/s
  height: 20 m
  viscosity: 1 mPa s
  min_aperture: 0.2 mm
events: {type: crack_break}
time: {end: 20 ms, safety: 0.5}
output: {enabled: false}
