# linear_softening on the two-triangle pair (crackle-law-test), h = 20 mm: peak f_t at o_p =
# 2 h f_t / p_n = 0.4 um; linear softening to o_r = o_p + 2 G_I / f_t = 3.7333 um, half way f_t / 2;
# the work over the path (2/3) f_t o_p + G_I = 5.8 J/m^2.
type: linear_softening
law: {tensile_strength: 3 MPa, G_I: 5 J/m^2, normal_penalty: 300 GPa, shear_penalty: 200 GPa}
element: {length: 30 mm, h: 20 mm}
paths:
  - name: opening through the softening branch
    opening: [0, 0.4 um, 4 um]
    slip: [0, 0, 0]
    steps: 2000
    expect:
      peak_sigma: 3 MPa
      dissipated: 5.8 J/m^2
      broken: true
      tolerance: 0.01
      at:
        - {opening: 2.0666667 um, sigma: 1.5 MPa, damage: 0.5}
