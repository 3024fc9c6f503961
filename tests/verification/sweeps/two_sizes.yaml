# Two coarse element sizes of the P-wave scene (tests/verification: sweep.csv has two rows).
scene: ../../../configs/verification/p_wave.yaml
parameters:
  geometry.mesh.size: [40 mm, 20 mm]
