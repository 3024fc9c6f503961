# One elastic block with no crack elements and no contact surfaces: nothing can touch, so the
# contact stage is dropped and the scene pays nothing for it.
geometry:
  domain: {rectangle: {min: [0, 0], max: [1 m, 0.5 m]}}
  mesh: {size: 0.1 m}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3}
contact: {type: penalty_contact, friction: 0.6}
time: {steps: 10}
output: {enabled: false}
