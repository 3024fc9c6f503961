# Accuracy against cost of Sneddon's pressurised crack in the element size along the crack, by
# factors of sqrt(2), automatic step at safety 0.5 (docs/accuracy.md):
#   crackle sweep configs/sweeps/sneddon_h.yaml --out out/sneddon_h
scene: ../verification/sneddon.yaml
description: Sneddon crack volume error against the element size along the crack
parameters:
  geometry.polylines.0.size: [10 mm, 7.07 mm, 5 mm, 3.54 mm, 2.5 mm, 1.77 mm, 1.25 mm]
