# Accuracy against cost of the Brazilian tensile strength in the time-step safety factor at
# h = 1.4 mm (docs/accuracy.md):
#   crackle sweep configs/sweeps/brazilian_safety.yaml --out out/brazilian_safety
scene: ../verification/brazilian_disc.yaml
description: Brazilian strength error against the time-step safety factor at h = 1.4 mm
parameters:
  time.safety: {from: 0.2, to: 1.0, count: 5, scale: linear}
