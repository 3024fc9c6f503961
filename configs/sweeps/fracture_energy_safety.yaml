# Accuracy against cost of the fracture energy in the time-step safety factor at h = 1.25 mm
# (docs/accuracy.md):
#   crackle sweep configs/sweeps/fracture_energy_safety.yaml --out out/fracture_energy_safety
scene: ../verification/fracture_bedding_tension.yaml
description: fracture energy error against the time-step safety factor at h = 1.25 mm
parameters:
  time.safety: {from: 0.2, to: 1.0, count: 5, scale: linear}
