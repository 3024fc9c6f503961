# A stiff fluid (K_f = 50 GPa) pumped into a small hole (R = 5 mm) of an elastic plate, slowly:
# the pressure follows the quasi-static compliance of the hole and the fluid,
# p = Q t / (pi R^2 (2 (1 + nu) / E + 1 / K_f)), and the run is stable at the automatic step.
geometry:
  domain: {rectangle: {min: [-0.1 m, -0.1 m], max: [0.1 m, 0.1 m]}}
  holes: [{name: well, center: [0, 0], radius: 5 mm, size: 0.5 mm}]
  mesh: {size: 8 mm, near_distance: 40 mm}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: 0.2}
loads:
  - {type: absorbing_boundary, boundary: [outer]}
fluid: {type: injection, source: well, rate: 2e-5 m^2/s, fluid_bulk_modulus: 50 GPa}
time: {end: 0.4 ms, safety: 0.9}
output: {enabled: false}
