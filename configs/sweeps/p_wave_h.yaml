# Accuracy against cost of the P-wave speed in element size h, by factors of sqrt(2), with the
# automatic step at safety 0.5 (docs/accuracy.md):
#   crackle sweep configs/sweeps/p_wave_h.yaml --out out/p_wave_h
scene: ../verification/p_wave.yaml
description: P-wave speed error against element size, automatic step at safety 0.5
parameters:
  geometry.mesh.size: [40 mm, 28.3 mm, 20 mm, 14.1 mm, 10 mm, 7.07 mm, 5 mm, 3.54 mm, 2.5 mm]
