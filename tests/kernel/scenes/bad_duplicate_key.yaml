# A block given twice: YAML keeps one silently; crackle refuses both, naming both lines.
geometry:
  domain: {rectangle: {min: [0, 0], max: [0.4 m, 0.2 m]}}
  mesh: {size: 40 mm}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, E: 3 GPa}
time: {steps: 20}
time: {steps: 40}
