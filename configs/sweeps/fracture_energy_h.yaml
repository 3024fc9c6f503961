# Accuracy against cost of the fracture energy dissipated on a bedding plane against G_I, in
# the element size h, automatic step at safety 0.5 (docs/accuracy.md):
#   crackle sweep configs/sweeps/fracture_energy_h.yaml --out out/fracture_energy_h
scene: ../verification/fracture_bedding_tension.yaml
description: fracture energy error against element size, automatic step at safety 0.5
parameters:
  geometry.mesh.size: [2.5 mm, 1.77 mm, 1.25 mm, 0.884 mm, 0.625 mm]
