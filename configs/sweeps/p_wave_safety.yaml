# Accuracy against cost of the P-wave speed in the time-step safety factor (dt = safety x the
# stable limit) at two element sizes: every combination (grid) (docs/accuracy.md):
#   crackle sweep configs/sweeps/p_wave_safety.yaml --out out/p_wave_safety
scene: ../verification/p_wave.yaml
description: P-wave speed error against the time-step safety factor at h = 10 mm and 5 mm
parameters:
  geometry.mesh.size: [10 mm, 5 mm]
  time.safety: {from: 0.2, to: 1.0, count: 5, scale: linear}
