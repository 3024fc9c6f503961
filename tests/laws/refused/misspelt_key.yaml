# A misspelt key: exit 2 at its place, with did-you-mean.
type: mode_I_cohesive
law: {tensile_strength: 5 MPa, G_I: 20 J/m^2, normal_penalty: 300 GPa, shear_penalty: 200 GPa}
paths:
  - name: opening
    opening: [0, 1 um]
    slip: [0, 0]
    expect: {peak_sigma: 5 MPa, tolerence: 0.01}
