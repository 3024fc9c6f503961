# The seed's example 2 against resolution: every element size times 1, 0.71 and 0.5 (the hole's
# 4 mm and the far field's 60 mm together), the committed scene otherwise (docs/hydrofrac.md,
# "Against resolution"; scripts/hydrofrac_study.py makes its table and figure):
#   crackle sweep configs/sweeps/example2_h.yaml --out out/example2_h
scene: ../hydrofrac/example2_bedding.yaml
description: the seed's example 2 at three resolutions
mode: zip
parameters:
  geometry.holes[0].size: [4 mm, 2.83 mm, 2 mm]
  geometry.mesh.size: [60 mm, 42.4 mm, 30 mm]
