# The P-wave speed error of other meshes of one size: Gmsh's random seed at three sizes, every
# combination (grid) (docs/accuracy.md):
#   crackle sweep configs/sweeps/p_wave_seed.yaml --out out/p_wave_seed
scene: ../verification/p_wave.yaml
description: P-wave speed error against the mesh seed at h = 20, 10 and 5 mm
parameters:
  geometry.mesh.size: [20 mm, 10 mm, 5 mm]
  geometry.mesh.seed: [1, 2, 3, 4]
