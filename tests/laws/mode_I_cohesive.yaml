# mode_I_cohesive on the two-triangle pair (crackle-law-test; docs/physics.md section 4), h = 20 mm:
# peak at o_p = 2 h f_t / p_n = 0.6667 um with sigma = f_t; pre-peak x = 1/2: (2x - x^2) f_t =
# 0.75 f_t; softening to o_r = o_p + G_I / (f_t I) = 11.02 um, I = 0.38631 (Munjiza's curve), half
# way sigma = f_t z(1/2) = 0.30414 f_t; the work over the path (2/3) f_t o_p + G_I = 22.222 J/m^2.
type: mode_I_cohesive
law: {tensile_strength: 5 MPa, G_I: 20 J/m^2, normal_penalty: 300 GPa, shear_penalty: 200 GPa}
element: {length: 30 mm, h: 20 mm, angle: 17 deg}
paths:
  - name: opening through the whole softening branch
    opening: [0, 0.66666667 um, 12 um]
    slip: [0, 0, 0]
    steps: 2000
    expect:
      peak_sigma: 5 MPa
      dissipated: 22.222 J/m^2
      broken: true
      tolerance: 0.01
      at:
        - {opening: 0.33333333 um, sigma: 3.75 MPa}
        - {opening: 5.8438922 um, sigma: 1.5206904 MPa, damage: 0.5}
  - name: opening to the peak and no further does not break
    opening: [0, 0.66666667 um]
    slip: [0, 0]
    expect: {peak_sigma: 5 MPa, broken: false, damage: 0, tolerance: 0.001}
