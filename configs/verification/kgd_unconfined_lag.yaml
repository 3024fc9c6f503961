# KGD without confinement: the fluid lag (issue 22; docs/fluid.md, "The fluid lag at zero
# confinement"). Water-like flow of a viscous fluid (0.1 Pa s) at Q = 0.01 m^2/s into a short
# notch on a straight bedding interface along y = 0 (Mode I cohesive, G_I = 5 J/m^2), no in-situ
# stress, plane strain, `fracture_flow`. E' = 21.3 GPa, mu' = 1.2 Pa s, K' = 1.04 MPa m^0.5, so
# K_m = K' / (E'^3 mu' Q)^(1/4) = 0.056: the early-time (zero confinement) regime of Garagash
# (2006) at small toughness, in which the crack runs far ahead of its fluid.
# With p >= 0 everywhere and no confinement the crack tip's stress intensity is positive, so it
# meets a small toughness only as a long, mostly empty crack loaded by a short fluid-filled core:
# the small-K_m asymptote (docs/fluid.md) puts the fluid front at xi_f = 0.711 Lambda^(3/2) K_m^2
# = 0.026 of the crack (Lambda = ln(1/xi_f) + 3/2 = 5.14), the front at 0.539 (E' Q^3 t^4 / mu')^(1/6)
# and the crack where LEFM puts it for the fluid's force F: F / sqrt(pi l) = K_Ic.
# The tensile strength (1 MPa) makes the cohesive zone (pi/8) E' G_I / sigma_t^2 = 42 mm, four
# elements of 10 mm: with 5 MPa it would be 1.7 mm, shorter than an element, and the crack would
# need 1.5 to 2 K_Ic to break an element (docs/fluid.md).
# tests/fracture_flow/test_kgd_viscosity.cpp checks xi_f, the front and K / K_Ic over the second
# half of the run; it reads E, nu, G_I, mu and Q as written here.
description: KGD without confinement, viscosity dominated (K_m = 0.056), the crack far ahead of its fluid
geometry:
  domain: {rectangle: {min: [-5 m, -5 m], max: [5 m, 5 m]}}
  region: rock
  polylines:
    - {name: notch, points: [-20 mm, 0, 20 mm, 0], size: 10 mm}
    - {name: path, points: [-3.5 m, 0, 3.5 m, 0], size: 10 mm}
  mesh: {size: 0.5 m, near_distance: 1 m}
materials:
  rock: {type: neo_hookean, E: 20 GPa, nu: 0.25, density: 2700 kg/m^3, damping: 0.1}
cracks:
  bulk: false
  interfaces:
    - {group: notch, kind: pre_existing, aperture: 20 um}
    - {group: path, kind: bedding, law: {type: mode_I_cohesive, tensile_strength: 1 MPa, G_I: 5 J/m^2}}
loads:
  - {type: absorbing_boundary, boundary: [outer]}
fluid: {type: fracture_flow, source: notch, rate: 0.01 m^2/s, viscosity: 0.1 Pa s, fluid_bulk_modulus: 0.44 GPa,
        wet: opened, G_I: 5 J/m^2}
time: {end: 6 ms, safety: 0.5}
output: {every: 0.5 ms, fields: [broken, damage, opening, wet, fluid_pressure, fluid_aperture]}
