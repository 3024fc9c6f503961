# The seed's example 1 against resolution: every element size times 1, 0.71 and 0.5 (the hole's
# 4 mm and the far field's 50 mm together), the committed scene otherwise (docs/hydrofrac.md,
# "Against resolution"; scripts/hydrofrac_study.py turns the variants' summaries into its table
# and figures):
#   crackle sweep configs/sweeps/example1_h.yaml --out out/example1_h
scene: ../hydrofrac/example1_clustering.yaml
description: the seed's example 1 at three resolutions
mode: zip
parameters:
  geometry.holes[0].size: [4 mm, 2.83 mm, 2 mm]
  geometry.mesh.size: [50 mm, 35.4 mm, 25 mm]
