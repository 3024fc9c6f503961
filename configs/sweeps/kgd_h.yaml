# Accuracy against cost of the toughness-dominated KGD fracture in the element size along its
# path (notch and interface together), automatic step at safety 0.5 (docs/accuracy.md):
#   crackle sweep configs/sweeps/kgd_h.yaml --out out/kgd_h
scene: ../verification/kgd_toughness.yaml
description: KGD half-length error against the element size along the path
mode: zip
parameters:
  geometry.polylines.0.size: [8 mm, 5.66 mm, 4 mm, 2.83 mm, 2 mm, 1.41 mm]
  geometry.polylines.1.size: [8 mm, 5.66 mm, 4 mm, 2.83 mm, 2 mm, 1.41 mm]
