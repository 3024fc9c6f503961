# A range of 1e9 values: refused at its count before one is made.
scene: small_flow.yaml
parameters:
  time.safety: {from: 0.1, to: 0.9, count: 1000000000}
