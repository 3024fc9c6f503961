# Names of regions and edge groups that the mesh does not have: placed at the name, with the
# nearest of the mesh's names.
geometry:
  domain: {rectangle: {min: [0, 0], max: [0.4 m, 0.2 m]}}
  mesh: {size: 40 mm}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3}
cracks:
  region: [rock, rok]
  law: {tensile_strength: 1 MPa, cohesion: 3 MPa, G_I: 1 J/m^2, G_II: 5 J/m^2}
  interfaces:
    - {group: lfet, kind: pre_existing}
time: {steps: 20}
