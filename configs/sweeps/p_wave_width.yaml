# The P-wave speed error of a strip four times as wide (0.32 m, probe lines lengthened with it)
# against the 0.08 m strip at three sizes: the i-th values together (zip) (docs/accuracy.md):
#   crackle sweep configs/sweeps/p_wave_width.yaml --out out/p_wave_width
scene: ../verification/p_wave.yaml
description: P-wave speed error of a 0.08 m and a 0.32 m wide strip at h = 20, 14.1 and 7.07 mm
mode: zip
parameters:
  geometry.mesh.size: [20 mm, 20 mm, 14.1 mm, 14.1 mm, 7.07 mm, 7.07 mm]
  geometry.domain.rectangle.max: ["[1.6, 0.08]", "[1.6, 0.32]", "[1.6, 0.08]", "[1.6, 0.32]", "[1.6, 0.08]", "[1.6, 0.32]"]
  geometry.polylines.0.points: ["[0.4, -0.01, 0.4, 0.09]", "[0.4, -0.01, 0.4, 0.33]", "[0.4, -0.01, 0.4, 0.09]",
                                "[0.4, -0.01, 0.4, 0.33]", "[0.4, -0.01, 0.4, 0.09]", "[0.4, -0.01, 0.4, 0.33]"]
  geometry.polylines.1.points: ["[1.2, -0.01, 1.2, 0.09]", "[1.2, -0.01, 1.2, 0.33]", "[1.2, -0.01, 1.2, 0.09]",
                                "[1.2, -0.01, 1.2, 0.33]", "[1.2, -0.01, 1.2, 0.09]", "[1.2, -0.01, 1.2, 0.33]"]
