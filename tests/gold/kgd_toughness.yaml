description: Reference results of configs/verification/kgd_toughness.yaml, one thread (tests/gold/gold.py;
  --update rewrites the values)
scene: configs/verification/kgd_toughness.yaml
set:
- post=[]
keys:
  steps:
    value: 39275
    abs: 0
  stable_dt_s:
    value: 1.0184918662042469e-07
    rel: 1.0e-09
  counts.triangles:
    value: 4742
    abs: 0
  counts.nodes:
    value: 2609
    abs: 0
  counts.crack_elements:
    value: 198
    abs: 0
  counts.broken_crack_elements:
    value: 81
    abs: 2
    rel: 0.02
  events.raw:
    value: 81
    abs: 2
    rel: 0.02
  events.clustered:
    value: 0
    abs: 2
    rel: 0.02
  energy_J_per_m.kinetic:
    value: 0.005708378260314256
    rel: 0.001
    abs: 1.0e-09
  energy_J_per_m.strain:
    value: 4.951288238655533
    rel: 0.001
    abs: 1.0e-09
  verification.error:
    value: 0.024485251851896095
    abs: 0.0001
  verification.expected:
    value: 0.09953133496062208
    rel: 1.0e-12
  verification.measured:
    value: 0.10196838476428835
    rel: 0.0001
  verification.pressure_Pa:
    value: 2319900.86105065
    rel: 0.0001
  verification.pressure_error:
    value: 0.025567590878431634
    abs: 0.0001
  verification.pressure_expected_Pa:
    value: 2262065.3008970185
    rel: 0.0001
  verification.time_s:
    value: 0.0020000097619795746
    rel: 0.0001
  fluid.breakdown_pressure_Pa:
    value: 6456353.729431364
    rel: 0.0001
  fluid.final_pressure_Pa:
    value: 2319900.86105065
    rel: 0.0001
  fluid.wet_elements:
    value: 101
    abs: 2
    rel: 0.02
  fluid.volume_balance_error:
    value: 3.356944482820286e-12
    abs: 1.0e-09
