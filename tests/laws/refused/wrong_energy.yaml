# A law test whose expectation is wrong (G_I taken for the whole work): crackle-law-test must say
# FAIL and exit 1, or a law test could never fail.
type: mode_I_cohesive
law: {tensile_strength: 5 MPa, G_I: 20 J/m^2, normal_penalty: 300 GPa, shear_penalty: 200 GPa}
element: {length: 30 mm, h: 20 mm}
paths:
  - name: opening
    opening: [0, 0.66666667 um, 12 um]
    slip: [0, 0, 0]
    expect: {dissipated: 20 J/m^2, broken: true, tolerance: 0.01}
