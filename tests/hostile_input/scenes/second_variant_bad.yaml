# Variant 1's time.safety (5) is out of range: the sweep is refused before variant 0 runs.
scene: small_flow.yaml
mode: grid
parameters:
  time.safety: [0.5, 5]
