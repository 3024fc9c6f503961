# Plane-strain P-wave speed: a smooth velocity pulse driven into the left end of a strip
# (1.6 m x 0.08 m) arrives at two probe lines x = 0.4 m and x = 1.2 m; the probe's measured
# speed, distance over the time between the two velocity peaks, is compared with
# c_p = sqrt((lambda + 2 mu) / rho) = 3651 m/s (E = 30 GPa, nu = 0.25, rho = 2700 kg/m^3).
# Rollers on top and bottom (v_y = 0, no shear traction) are exact for the plane wave.
# The probe lines are embedded polylines, so the mesh has nodes on them at every size.
# The run ends at 0.5 ms, before the reflection from the free right end (at x = 1.2 m
# after 2.0 m / c_p = 0.55 ms) comes back to the second probe.
#   crackle run configs/verification/p_wave.yaml --set geometry.mesh.size=5mm
# The same strip carries a plane S-wave (c_s = 2108 m/s) with --set loads.0.vx=0
# loads.0.vy=0.01 loads.1.x=true loads.1.y=false monitors.0.wave=s monitors.0.component=y
# time.end=0.8ms (tests/verification).
# swept by configs/sweeps/p_wave_h.yaml and p_wave_safety.yaml (docs/accuracy.md).
description: P-wave speed between two probes in a strip, against c_p
geometry:
  domain: {rectangle: {min: [0, 0], max: [1.6 m, 0.08 m]}}
  region: rock
  polylines:
    - {name: probe_a, points: [0.4 m, -0.01 m, 0.4 m, 0.09 m]}
    - {name: probe_b, points: [1.2 m, -0.01 m, 1.2 m, 0.09 m]}
  mesh: {size: 10 mm}
materials:
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3}
loads:
  # A half-sine pulse of 88 us: 0.32 m long, 32 elements at the default size.
  - {type: prescribed_velocity, boundary: [left], vx: 0.01 m/s, history: {shape: half_sine, duration: 88 us}}
  - {type: fixed, boundary: [top, bottom], x: false}
monitors:
  - {type: wave_speed_probe, material: rock, wave: p, component: x, probes: [0.4 m, 1.2 m]}
time: {end: 0.5 ms, safety: 0.5}
output: {enabled: false}
