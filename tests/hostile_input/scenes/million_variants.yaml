# 1000 x 1000 = 1e6 variants: refused before any runs, with the estimate.
scene: small_flow.yaml
parameters:
  time.safety: {from: 0.1, to: 0.9, count: 1000}
  fluid.rate: {from: 1e-4 m^2/s, to: 1e-3 m^2/s, count: 1000}
