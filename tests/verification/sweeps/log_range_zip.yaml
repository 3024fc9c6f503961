# Three coarse sizes from a log range, each with its own safety factor (mode zip).
scene: ../../../configs/verification/p_wave.yaml
mode: zip
parameters:
  geometry.mesh.size: {from: 40 mm, to: 20 mm, count: 3, scale: log}
  time.safety: [0.5, 0.4, 0.3]
