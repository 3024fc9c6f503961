geometry:
  domain: {rectangle: {min: [0, 0], max: [1 m, 0.5 m]}}
  mesh: {size: 0.1 m}
time: {end: 1 ms, dt: 1 ms}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3}
