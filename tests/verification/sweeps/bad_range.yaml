# A misspelt key in a range: refused at its place.
scene: ../../../configs/verification/p_wave.yaml
parameters:
  time.safety:
    from: 0.2
    to: 1.0
    cout: 5
