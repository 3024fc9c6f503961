description: Reference results of configs/verification/two_blocks_collision.yaml, one thread (tests/gold/gold.py;
  --update rewrites the values)
scene: configs/verification/two_blocks_collision.yaml
set:
- post=[]
keys:
  steps:
    value: 2890
    abs: 0
  stable_dt_s:
    value: 3.1144513442450727e-07
    rel: 1.0e-09
  counts.triangles:
    value: 490
    abs: 0
  counts.nodes:
    value: 1470
    abs: 0
  counts.crack_elements:
    value: 705
    abs: 0
  counts.broken_crack_elements:
    value: 0
    abs: 2
    rel: 0.02
  events.raw:
    value: 0
    abs: 2
    rel: 0.02
  events.clustered:
    value: 0
    abs: 2
    rel: 0.02
  energy_J_per_m.kinetic:
    value: 46.41653490524791
    rel: 0.001
    abs: 1.0e-09
  energy_J_per_m.strain:
    value: 0.6315810284201168
    rel: 0.001
    abs: 1.0e-09
