# A run that would stop before it starts, and outputs at no interval: refused at their keys.
geometry:
  domain: {rectangle: {min: [0, 0], max: [0.4 m, 0.2 m]}}
  mesh: {size: 40 mm}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3}
time:
  end: -1 ms
output:
  every: 0 s
