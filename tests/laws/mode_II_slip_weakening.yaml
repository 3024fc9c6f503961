# mode_II_slip_weakening on the two-triangle pair (crackle-law-test; docs/physics.md section 5),
# h = 20 mm, held at o = -sigma_n h / p_n = -0.4 um (sigma_n = 6 MPa, friction f_r = sigma_n tan 30
# deg = 3.4641 MPa): peak tau = c + f_r = 15.464 MPa at s_p = 2 h (c + f_r) / p_t = 3.0928 um;
# softening to s_r = s_p + G_II / (c I) = 20.350 um (I = 0.38631), half way tau = f_r + c z(1/2) =
# 7.1138 MPa; the work over the path (2/3)(c + f_r) s_p + G_II + f_r (s_r - s_p) = 171.67 J/m^2.
type: mode_II_slip_weakening
law: {cohesion: 12 MPa, friction_angle: 30 deg, G_II: 80 J/m^2, normal_penalty: 300 GPa, shear_penalty: 200 GPa}
element: {length: 30 mm, h: 20 mm}
paths:
  - name: slip under 6 MPa of compression through the softening branch
    opening: [-0.4 um, -0.4 um, -0.4 um]
    slip: [0, 3.0928203 um, 20.552 um]
    steps: 4000
    expect:
      peak_tau: 15.464102 MPa
      dissipated: 171.667 J/m^2
      broken: true
      tolerance: 0.01
      at:
        - {slip: 11.721530 um, tau: 7.1137585 MPa, damage: 0.5}
