# KGD, toughness dominated (physics.md section 16): rate injection into a weak straight bedding
# interface along y = 0, no in-situ stress, plane strain. The `injection` driver has one pressure
# in the whole wet fracture (no viscosity): the toughness-dominated limit, in which the state
# depends on the injected volume V = Q t alone (Griffith + Sneddon's volume):
#   l = 0.932388 (E' Q t / K')^(2/3),  p = 0.183074 (K'^4 / (E' Q t))^(1/3),
#   K' = 4 sqrt(2/pi) K_Ic, K_Ic = sqrt(E' G_I), E' = E / (1 - nu^2).
# Here E' = 32 GPa, K_Ic = 1.265 MPa m^0.5, K' = 4.04 MPa m^0.5: l reaches the notch's
# half-length (10 mm, 5 elements) at 0.064 ms and 99.5 mm (50 elements of 2 mm) at 2 ms, where
# p = 2.26 MPa. The tip then runs at (2/3) l / t = 33 m/s, 1.7 % of the Rayleigh speed
# (quasi-static), and the plate (2 m, absorbing edges) is 10 l wide.
# The bedding's Mode I law: l_ch = E' G_I / f_t^2 = 8.2 mm (4 elements); the cohesive zone (damaged,
# not yet broken) is about 10 mm long, a tenth of l at the end. Its pre-peak energy
# (2/3) f_t o_p, o_p = 2 h f_t / p_n, adds about 3 % to G_I (p_n = 10 E).
# `wet: opened`: the fluid enters an element as soon as it is damaged past its peak, so the
# cohesive zone is wet (no fluid lag), as in the closed form. With the default `wet: broken` the
# cohesive zone is dry, a fluid lag as long as the process zone, which lowers the stress intensity
# of the pressure by about (2/pi) sqrt(2 lag / l) (30 % here): that run gives p 1.5 times and l
# 0.8 times the closed form; and each element that joins brings its dry opening into a stiff fluid,
# so the pressure falls to zero for a few steps at every join.
# tests/hydrofrac/test_kgd.cpp checks l (the fluid front), p and the t^(-1/3) decay over the last
# third of the run; it reads E, nu, G_I and Q as written here.
description: KGD fracture, toughness dominated, lumped injection into a weak interface
geometry:
  domain: {rectangle: {min: [-1 m, -1 m], max: [1 m, 1 m]}}
  region: rock
  polylines:
    # The notch first: the path's middle piece, which it overlaps, is the notch's.
    - {name: notch, points: [-10 mm, 0, 10 mm, 0], size: 2 mm}
    - {name: path, points: [-0.2 m, 0, 0.2 m, 0], size: 2 mm}
  mesh: {size: 0.1 m, near_distance: 0.3 m}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: 0.1}
cracks:
  bulk: false
  interfaces:
    # The source: open from the start, with an aperture so that the cavity starts with volume
    # (4e-6 m^2). The fluid's compression, V p / K_f, is a few % of the injected volume at the
    # breakdown and under 0.3 % of it over the last third of the run.
    - {group: notch, kind: pre_existing, aperture: 0.2 mm}
    - {group: path, kind: bedding, law: {type: mode_I_cohesive, tensile_strength: 14 MPa, G_I: 50 J/m^2}}
loads:
  - {type: absorbing_boundary, boundary: [outer]}
fluid: {type: injection, source: notch, rate: 2.2e-3 m^2/s, fluid_bulk_modulus: 2.2 GPa, wet: opened}
# The fluid front's half-length and the pressure against KGD, into summary.json's verification
# (and so into `crackle sweep`: configs/sweeps/kgd_h.yaml).
monitors:
  - {type: kgd_probe, groups: [notch, path], rate: 2.2e-3 m^2/s, G_I: 50 J/m^2}
time: {end: 2 ms, safety: 0.5}
output: {every: 0.1 ms, fields: [broken, damage, opening, wet, fluid_pressure]}
