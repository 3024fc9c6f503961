# Accuracy against cost of the Brazilian tensile strength 2P/(pi D t) against f_t in the element
# size h, by factors of about sqrt(2), automatic step at safety 0.5 (docs/accuracy.md):
#   crackle sweep configs/sweeps/brazilian_h.yaml --out out/brazilian_h
scene: ../verification/brazilian_disc.yaml
description: Brazilian strength error against element size, automatic step at safety 0.5
parameters:
  geometry.mesh.size: [2.8 mm, 2 mm, 1.4 mm, 1 mm, 0.7 mm]
