# The seed's example 3 (Zhao et al. 2014, section 5.3): hydraulic fracturing in a naturally
# fractured formation. The stresses and the borehole of example 2 (sigma_v = 65 MPa, sigma_h =
# 50 MPa, six perforations); a simplified DFN of two fracture sets at +45 and -45 deg to the
# principal stresses (geometry.fracture_sets). The HF tends to follow the DFN locally and
# sigma_1 globally; events in intact rock (HF) and on the DFN (reactivation) are post-processed
# as two populations (filter.interface).
#   crackle check configs/hydrofrac/example3_dfn.yaml
#   crackle run configs/hydrofrac/example3_dfn.yaml --out out/example3
# Results against the seed's (b_HF = 0.61, b_DFN = 1.59, D 0.27 on the main fracture and 1.69
# with the DFN events): docs/hydrofrac.md. Rock, crack, casing, contact and fluid values and
# their sources: as example1_clustering.yaml (the same in all three).
#
# The DFN is a weak cohesive interface (kind: bedding in crackle's terms), not `pre_existing`:
# a pre_existing crack element is broken from t = 0 and never breaks again, so it can never be
# a raw event (crack_break reports breaking elements only) and a `filter: {interface:
# [pre_existing]}` population would always be empty; the seed's DFN "strength parameters" make
# its fractures cohesive too. Its events carry interface `bedding` in events.csv.
description: "Seed example 3: HF in a DFN of two sets at +-45 deg, sigma_v = 65 MPa, sigma_h = 50 MPa, six perforations"
geometry:
  domain: {rectangle: {min: [-1.2 m, -1.5 m], max: [1.2 m, 1.5 m]}}
  region: rock
  holes:
    - name: borehole
      center: [0, 0]
      radius: 50 mm
      size: 4 mm
      rings: [{material: steel, thickness: 8 mm}, {material: cement, thickness: 17 mm}]
      perforations:
        - {direction: 0 deg, length: 0.15 m, width: 8 mm}
        - {direction: 60 deg, length: 0.15 m, width: 8 mm}
        - {direction: 120 deg, length: 0.15 m, width: 8 mm}
        - {direction: 180 deg, length: 0.15 m, width: 8 mm}
        - {direction: 240 deg, length: 0.15 m, width: 8 mm}
        - {direction: 300 deg, length: 0.15 m, width: 8 mm}
  # Two sets of natural fractures at +-45 deg to the principal stresses: traces 0.35 m apart,
  # segments 0.3 m long with 0.2 m rock bridges between them, random offsets from the seeds.
  fracture_sets:
    - {name: dfn_a, orientation: 45 deg, spacing: 0.35 m, length: 0.3 m, gap: 0.2 m, seed: 3}
    - {name: dfn_b, orientation: -45 deg, spacing: 0.35 m, length: 0.3 m, gap: 0.2 m, seed: 7}
  mesh: {size: 60 mm, near_distance: 1.0 m}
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
  region: [rock]
  # Mixed-mode crack law (Lisjak et al. 2013; Munjiza 2004): f_t 6 MPa, c 20 MPa (about 3 f_t),
  # phi 30 deg, G_I 30 J/m^2, G_II 150 J/m^2 (about 5 G_I): within the ranges of the FDEM
  # calibrations of the Grasselli group (tensile strengths of a few to about 10 MPa, fracture
  # energies of tens of J/m^2 in Mode I and several times that in Mode II); the penalties 10 E
  # (penalty_factor 10: Munjiza 2004 and Y-Geo recommend 10 to 100 times E; the low end keeps
  # the explicit step longest). Characteristic length E G_I / f_t^2 = 25 mm, about the size of
  # the largest elements the fractures reach (3 to 27 mm in example 1).
  law: {type: mixed_mode, tensile_strength: 6 MPa, cohesion: 20 MPa, friction_angle: 30 deg,
        G_I: 30 J/m^2, G_II: 150 J/m^2, penalty_factor: 10}
  # Natural fractures: cohesive but weak, f_t 1 MPa, c 2 MPa, phi 25 deg, G_I 5 J/m^2, G_II
  # 20 J/m^2 (about a sixth of the rock's strength and energies, joints of low cohesion: our
  # choice; natural discontinuities as weak interfaces follow Lisjak et al. 2014b, cited by the
  # seed). Under the in-situ stresses alone their Mohr-Coulomb strength (about 29 MPa at
  # sigma_n = 57.5 MPa) stays above the 7.5 MPa shear on them, so they reactivate only where
  # the hydraulic fracture loads them.
  interfaces:
    - {group: dfn_a, kind: bedding, law: {type: mixed_mode, tensile_strength: 1 MPa, cohesion: 2 MPa, friction_angle: 25 deg, G_I: 5 J/m^2, G_II: 20 J/m^2, penalty_factor: 10}}
    - {group: dfn_b, kind: bedding, law: {type: mixed_mode, tensile_strength: 1 MPa, cohesion: 2 MPa, friction_angle: 25 deg, G_I: 5 J/m^2, G_II: 20 J/m^2, penalty_factor: 10}}
# Broken faces press and slide on each other: penalty contact with the rock's E as its penalty
# (Munjiza 2004: a contact penalty of the order of E; the plugin's default would be the largest
# E, the steel's, and a 2.6 times shorter step), Coulomb friction 0.6 (phi 31 deg, as the
# crack law's residual friction).
contact: {type: penalty_contact, normal_penalty: 30 GPa, friction: 0.6}
loads:
  - {type: in_situ_stress, xx: -50 MPa, yy: -65 MPa, excavated: [borehole], excavation_time: 0.3 ms}
  - {type: absorbing_boundary, boundary: [outer]}
# As example 2.
fluid:
  type: injection
  source: borehole
  rate: 0.4 m^2/s
  history: {shape: table, times: [0, 0.4 ms, 0.5 ms], values: [0, 0, 1]}
events: {type: crack_break}
time: {end: 4.5 ms, safety: 0.5}
output: {every: 0.1 ms, fields: [displacement, velocity, sigma_1, damage, broken, mode, interface, wet, fluid_pressure]}
post:
  - {name: fractures, type: spatial_clustering}
  - {name: segments, type: kde_temporal_clustering}
  - {name: clusters, type: equivalent_events}
  - {name: b_all, type: b_value, events: raw}
  - {name: b_hf, type: b_value, events: raw, filter: {interface: [intact_rock]}}
  - {name: b_dfn, type: b_value, events: raw, filter: {interface: [bedding]}}
  - {name: D_hf, type: d_value, events: raw, min_pairs: 10, filter: {interface: [intact_rock]}}
  - {name: D_all, type: d_value, events: raw, min_pairs: 10}
  - {name: D_main, type: d_value, events: raw, min_pairs: 10, filter: {fracture: [largest]}}
  # Issue 23's study (docs/hydrofrac.md, "Against resolution"): b of the source's moment magnitude,
  # b-positive (insensitive to Mc) on both magnitudes, and b of the equivalent events (few: n shown).
  - {name: b_moment, type: b_value, events: raw, magnitude: moment}
  - {name: b_plus, type: b_value, events: raw, method: b_positive}
  - {name: b_plus_moment, type: b_value, events: raw, magnitude: moment, method: b_positive}
  - {name: b_eq, type: b_value, events: clustered, min_events: 3}
  - {name: fmd_hf, type: fmd_figure, b_value: b_hf, title: "Example 3: FMD of the HF (intact rock) events"}
  - {name: fmd_dfn, type: fmd_figure, b_value: b_dfn, title: "Example 3: FMD of the DFN (reactivation) events"}
  - {name: density, type: density_figure, title: "Example 3: failure density of the main fracture and the fluid pressure"}
  - {name: map, type: fracture_map_figure, events: raw, title: "Example 3: raw events over sigma_1 (size ~ log energy)"}
