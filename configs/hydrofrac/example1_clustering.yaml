# The seed's example 1 (Zhao et al. 2014, section 5.1): hydraulic fracturing from a cased,
# cemented borehole perforated towards east, under equal in-situ stresses
# sigma_v = sigma_h = 25 MPa. Fluid is pumped at a constant rate into the lumped cavity (the
# borehole and its perforation slot); the fracture grows east from the perforation tip in bursts
# (the pressure builds up, a segment breaks, the new volume drops the pressure, the front stops)
# and the post pipeline splits the continuous fracture into equivalent events (spatial
# clustering, then the diffusion KDE of the failure times), with their propagation speeds.
#   crackle check configs/hydrofrac/example1_clustering.yaml
#   crackle run configs/hydrofrac/example1_clustering.yaml --out out/example1
# See docs/hydrofrac.md ("The seed's three scenes") for the run time, the results and how they
# compare with the seed's (speeds 870 and 630 m/s).
#
# The seed's Table 1 (rock, crack and penalty properties) did not survive text extraction; the
# values below are chosen within the ranges of the same group's FDEM literature (Mahabadi et
# al. 2010 and 2012 (Y-Geo), Lisjak et al. 2013 and 2014, Zhao et al. 2014) for a hard
# reservoir rock. They are round values of those orders, not copied from one paper's table (no
# table was at hand to check them against); the same rock and crack values are used in all
# three scenes (example2_bedding.yaml, example3_dfn.yaml).
description: "Seed example 1: HF from a cased borehole perforated east, sigma_v = sigma_h = 25 MPa"
geometry:
  domain: {rectangle: {min: [-1.2 m, -1.2 m], max: [1.8 m, 1.2 m]}}
  region: rock
  holes:
    # A 100 mm borehole with a steel casing and a cement sheath, as the seed's Fig. 4b; one
    # perforation tunnel east, 8 mm wide, 0.15 m from the casing's inner wall (through the
    # rings into the rock).
    - name: borehole
      center: [0, 0]
      radius: 50 mm
      size: 4 mm
      rings: [{material: steel, thickness: 8 mm}, {material: cement, thickness: 17 mm}]
      perforations: [{direction: 0 deg, length: 0.15 m, width: 8 mm}]
  mesh: {size: 50 mm, near_distance: 1.2 m}
materials:
  # Rock: E 30 GPa, nu 0.25, 2700 kg/m^3, the order of the granites and hard rocks of the FDEM
  # calibrations (Mahabadi et al. 2010, Barre granite; Lisjak et al. 2014, AE in brittle rock)
  # and of this repository's other scenes. Damping xi 0.1: light viscous damping
  # of the element modes (Y-Geo's eta = h xi sqrt(E rho)), enough to keep the quasi-static
  # pressurisation free of ringing while the fracture's waves still radiate.
  rock: {type: neo_hookean, E: 30 GPa, nu: 0.25, density: 2700 kg/m^3, damping: 0.1}
  # Casing: steel, E 200 GPa, nu 0.3, 7850 kg/m^3 (handbook values; physics.md section 10).
  steel: {type: neo_hookean, E: 200 GPa, nu: 0.3, density: 7850 kg/m^3, damping: 0.1}
  # Cement sheath: class G oil-well cement, E about 10-15 GPa, nu 0.2, 1900 kg/m^3 (typical
  # values of well-cement studies); unbreakable here, as the seed's casing.
  cement: {type: neo_hookean, E: 12 GPa, nu: 0.2, density: 1900 kg/m^3, damping: 0.1}
cracks:
  region: [rock]            # crack elements between every pair of rock triangles; casing and cement unbreakable
  # Mixed-mode crack law (Lisjak et al. 2013; Munjiza 2004): f_t 6 MPa, c 20 MPa (about 3 f_t),
  # phi 30 deg, G_I 30 J/m^2, G_II 150 J/m^2 (about 5 G_I): within the ranges of the FDEM
  # calibrations of the Grasselli group (tensile strengths of a few to about 10 MPa, fracture
  # energies of tens of J/m^2 in Mode I and several times that in Mode II); the penalties 10 E
  # (penalty_factor 10: Munjiza 2004 and Y-Geo recommend 10 to 100 times E; the low end keeps
  # the explicit step longest). Characteristic length E G_I / f_t^2 = 25 mm, about the size of
  # the largest elements the fractures reach (3 to 27 mm in example 1).
  law: {type: mixed_mode, tensile_strength: 6 MPa, cohesion: 20 MPa, friction_angle: 30 deg,
        G_I: 30 J/m^2, G_II: 150 J/m^2, penalty_factor: 10}
# Broken faces press and slide on each other: penalty contact with the rock's E as its penalty
# (Munjiza 2004: a contact penalty of the order of E; the plugin's default would be the largest
# E, the steel's, and a 2.6 times shorter step), Coulomb friction 0.6 (phi 31 deg, as the
# crack law's residual friction).
contact: {type: penalty_contact, normal_penalty: 30 GPa, friction: 0.6}
loads:
  # sigma_0 in every triangle (rock, cement and steel alike) with sigma_0 n on every free edge;
  # the borehole (casing wall and perforation) is excavated over the first 0.3 ms so that the
  # rock and the liner reach the equilibrium of a drilled, cased hole without a shock.
  - {type: in_situ_stress, xx: -25 MPa, yy: -25 MPa, excavated: [borehole], excavation_time: 0.3 ms}
  - {type: absorbing_boundary, boundary: [outer]}
# The seed's lumped fluid (physics.md section 10): water (K_f 2.2 GPa) pumped at a constant
# rate into the borehole and the perforation, ramped in between 0.4 and 0.5 ms (after the
# excavation); the wet cavity grows through every broken crack element connected to it.
fluid:
  type: injection
  source: borehole
  rate: 0.1 m^2/s
  history: {shape: table, times: [0, 0.4 ms, 0.5 ms], values: [0, 0, 1]}
events: {type: crack_break}
# Geophones (docs/seismograms.md): a line of 13 receivers 0.8 m north of the fracture's line and
# three south of it, velocity every 1 us, into results.h5 /series/geophones and geophones/*.mseed.
monitors:
  - type: geophones
    line: {from: [-0.9 m, 0.8 m], to: [1.5 m, 0.8 m], count: 13}
    receivers: [{at: [-0.9 m, -0.8 m], station: S01}, {at: [0.3 m, -0.8 m], station: S02},
                {at: [1.5 m, -0.8 m], station: S03}]
    quantity: velocity
    every: 1 us
    network: CK
time: {end: 5.5 ms, safety: 0.5}
output: {every: 0.1 ms, fields: [displacement, velocity, sigma_1, damage, broken, mode, interface, wet, fluid_pressure]}
post:
  - {name: fractures, type: spatial_clustering}
  - {name: segments, type: kde_temporal_clustering}
  - {name: clusters, type: equivalent_events}          # clustered_events.csv, with speed_m_s
  - {name: b_raw, type: b_value, events: raw}
  - {name: D_raw, type: d_value, events: raw, min_pairs: 10}
  - {name: fmd, type: fmd_figure, b_value: b_raw, title: "Example 1: FMD of the raw events"}
  - {name: density, type: density_figure, title: "Example 1: failure density of the main fracture and the fluid pressure"}
  - {name: map, type: fracture_map_figure, events: raw, title: "Example 1: raw events over sigma_1 (size ~ log energy)"}
  # Issue 23's study (docs/hydrofrac.md, "Against resolution"): b of the source's moment magnitude,
  # b-positive (insensitive to Mc) on both magnitudes, and b of the equivalent events (few: n shown).
  - {name: b_moment, type: b_value, events: raw, magnitude: moment}
  - {name: b_plus, type: b_value, events: raw, method: b_positive}
  - {name: b_plus_moment, type: b_value, events: raw, magnitude: moment, method: b_positive}
  - {name: b_eq, type: b_value, events: clustered, min_events: 3}
  - {name: located, type: waveform_location, events: clustered}  # located_events.csv against the equivalent events
  - {name: seismograms, type: seismogram_figure, events: clustered, start: 1 ms,
     title: "Example 1: v_y at the geophones, equivalent events in red"}
