# An unknown output field: found by `check`, and by `run` before the first step (fields are
# known once the processes have set up: the fluid driver adds wet and fluid_pressure).
geometry:
  domain: {rectangle: {min: [0, 0], max: [0.4 m, 0.2 m]}}
  mesh: {size: 40 mm}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3}
time: {steps: 10}
output: {fields: [displacement, sigma_one]}
