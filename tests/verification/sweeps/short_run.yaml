# The second run ends before the pulse reaches the far probe: recorded as failed, the sweep goes
# on and exits 1.
scene: ../../../configs/verification/p_wave.yaml
parameters:
  geometry.mesh.size: [40 mm]
  time.end: [0.5 ms, 0.2 ms]
