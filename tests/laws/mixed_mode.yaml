# mixed_mode on the two-triangle pair (crackle-law-test; docs/physics.md section 6): along pure
# opening it is the Mode I law (mode_I_cohesive.yaml's closed forms), along slip under
# compression the Mode II law (mode_II_slip_weakening.yaml's), with the same parameters.
type: mixed_mode
law: {tensile_strength: 5 MPa, cohesion: 12 MPa, friction_angle: 30 deg, G_I: 20 J/m^2, G_II: 80 J/m^2,
      normal_penalty: 300 GPa, shear_penalty: 200 GPa}
element: {length: 30 mm, h: 20 mm}
paths:
  - name: pure opening
    opening: [0, 0.66666667 um, 12 um]
    slip: [0, 0, 0]
    steps: 2000
    expect: {peak_sigma: 5 MPa, dissipated: 22.222 J/m^2, broken: true, tolerance: 0.01}
  - name: slip under 6 MPa of compression
    opening: [-0.4 um, -0.4 um, -0.4 um]
    slip: [0, 3.0928203 um, 20.552 um]
    steps: 4000
    expect: {peak_tau: 15.464102 MPa, dissipated: 171.667 J/m^2, broken: true, tolerance: 0.01}
