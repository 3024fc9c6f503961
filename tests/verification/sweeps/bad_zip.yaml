# zip pairs the i-th values: lists of unequal length are refused.
scene: ../../../configs/verification/p_wave.yaml
mode: zip
parameters:
  geometry.mesh.size: [40 mm, 20 mm]
  time.safety: [0.2, 0.5, 0.8]
