# The smallest variant of configs/sweeps/example1_h.yaml (the committed resolution), to 3.5 ms
# (its first three bursts: 50 events), for the ctest that runs the resolution study's chain
# end to end: sweep, summaries, scripts/hydrofrac_study.py's table.
scene: ../../../configs/hydrofrac/example1_clustering.yaml
mode: zip
parameters:
  geometry.holes[0].size: [4 mm]
  geometry.mesh.size: [50 mm]
  time.end: [3.5 ms]
