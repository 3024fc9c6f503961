# Sneddon's pressurised crack (physics.md section 16): a pre-existing straight crack of
# half-length a = 0.1 m in a plate 40 a wide, pressurised by the fluid (pressure control) and
# brought to rest: opening w(x) = 4 (1 - nu^2) p / E sqrt(a^2 - x^2), volume 2 pi (1 - nu^2) p a^2 / E.
# Crack elements only on the crack (cracks.bulk: false): elsewhere plain FEM triangles, whose
# stiffness no penalty spring softens. tests/fluid checks it over three element sizes.
description: Sneddon crack under 10 MPa, static
geometry:
  domain: {rectangle: {min: [-2 m, -2 m], max: [2 m, 2 m]}}
  polylines:
    - {name: crack, points: [-0.1 m, 0, 0.1 m, 0], size: 5 mm}
  mesh: {size: 0.1 m, near_distance: 1 m}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: 0.2}
cracks:
  bulk: false
  interfaces: [{group: crack, kind: pre_existing}]
loads:
  - {type: absorbing_boundary, boundary: [outer]}
fluid:
  type: injection
  source: crack
  pressure: 10 MPa
  history: {shape: ramp, rise: 1 ms}
monitors:
  - {type: sneddon_probe, group: crack, pressure: 10 MPa, from: 2 ms}
time: {end: 2.5 ms, safety: 0.5}
output: {every: 0.25 ms}
