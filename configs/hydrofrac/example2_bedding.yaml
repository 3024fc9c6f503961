# The seed's example 2 (Zhao et al. 2014, section 5.2): hydraulic fracturing across horizontal
# bedding planes, sigma_v = 65 MPa (yy), sigma_h = 50 MPa (xx) (a completion depth of about
# 2.5 km, K0 = 0.77), a cased and cemented borehole perforated in six directions (0, 60, ...,
# 300 deg). The fracture turns towards sigma_1 (vertical) and crosses or enters the bedding
# planes, weaker interfaces with their own crack law.
#   crackle check configs/hydrofrac/example2_bedding.yaml
#   crackle run configs/hydrofrac/example2_bedding.yaml --out out/example2
# Results against the seed's (b = 1.20, D = 0.47): docs/hydrofrac.md. Rock, crack, casing,
# contact and fluid values and their sources: as example1_clustering.yaml (the same in all three).
description: "Seed example 2: HF across horizontal bedding planes, sigma_v = 65 MPa, sigma_h = 50 MPa, six perforations"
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
  # Horizontal bedding planes 0.2 m apart, the nearest 0.25 m above and below the borehole
  # (the perforation tips at 60 and 120 deg lie at y = 0.17 m).
  polylines:
    - {name: bed_1, points: [-1.5 m, -1.25 m, 1.5 m, -1.25 m]}
    - {name: bed_2, points: [-1.5 m, -1.05 m, 1.5 m, -1.05 m]}
    - {name: bed_3, points: [-1.5 m, -0.85 m, 1.5 m, -0.85 m]}
    - {name: bed_4, points: [-1.5 m, -0.65 m, 1.5 m, -0.65 m]}
    - {name: bed_5, points: [-1.5 m, -0.45 m, 1.5 m, -0.45 m]}
    - {name: bed_6, points: [-1.5 m, -0.25 m, 1.5 m, -0.25 m]}
    - {name: bed_7, points: [-1.5 m, 0.25 m, 1.5 m, 0.25 m]}
    - {name: bed_8, points: [-1.5 m, 0.45 m, 1.5 m, 0.45 m]}
    - {name: bed_9, points: [-1.5 m, 0.65 m, 1.5 m, 0.65 m]}
    - {name: bed_10, points: [-1.5 m, 0.85 m, 1.5 m, 0.85 m]}
    - {name: bed_11, points: [-1.5 m, 1.05 m, 1.5 m, 1.05 m]}
    - {name: bed_12, points: [-1.5 m, 1.25 m, 1.5 m, 1.25 m]}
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
  # Bedding planes: weak cohesive interfaces (the seed, after Lisjak et al. 2014b: bedding
  # planes as weak interfaces; the values are our choice): f_t 1 MPa, c 2 MPa, G_I 5 J/m^2, G_II
  # 20 J/m^2 (about a sixth of the rock's), and a low friction angle of 15 deg, that of
  # clay-rich bedding surfaces; penalties as the rock's. (At a third of the rock's strength and
  # energy with phi 30 deg, no bedding element broke in 4.5 ms: docs/hydrofrac.md.) Under the
  # in-situ stresses alone there is no shear on a horizontal plane, so the beds start intact.
  interfaces:
    - {group: bed_1, kind: bedding, law: &bed {type: mixed_mode, tensile_strength: 1 MPa, cohesion: 2 MPa, friction_angle: 15 deg, G_I: 5 J/m^2, G_II: 20 J/m^2, penalty_factor: 10}}
    - {group: bed_2, kind: bedding, law: *bed}
    - {group: bed_3, kind: bedding, law: *bed}
    - {group: bed_4, kind: bedding, law: *bed}
    - {group: bed_5, kind: bedding, law: *bed}
    - {group: bed_6, kind: bedding, law: *bed}
    - {group: bed_7, kind: bedding, law: *bed}
    - {group: bed_8, kind: bedding, law: *bed}
    - {group: bed_9, kind: bedding, law: *bed}
    - {group: bed_10, kind: bedding, law: *bed}
    - {group: bed_11, kind: bedding, law: *bed}
    - {group: bed_12, kind: bedding, law: *bed}
# Broken faces press and slide on each other: penalty contact with the rock's E as its penalty
# (Munjiza 2004: a contact penalty of the order of E; the plugin's default would be the largest
# E, the steel's, and a 2.6 times shorter step), Coulomb friction 0.6 (phi 31 deg, as the
# crack law's residual friction).
contact: {type: penalty_contact, normal_penalty: 30 GPa, friction: 0.6}
loads:
  - {type: in_situ_stress, xx: -50 MPa, yy: -65 MPa, excavated: [borehole], excavation_time: 0.3 ms}
  - {type: absorbing_boundary, boundary: [outer]}
# As example 1, at four times the rate: the breakdown pressure under 50/65 MPa is about 1.7
# times example 1's, and the time to reach it is kept short.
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
  - {name: b_raw, type: b_value, events: raw}
  - {name: D_raw, type: d_value, events: raw, min_pairs: 10}
  - {name: b_bedding, type: b_value, events: raw, filter: {interface: [bedding]}}
  # Issue 23's study (docs/hydrofrac.md, "Against resolution"): b of the source's moment magnitude,
  # b-positive (insensitive to Mc) on both magnitudes, and b of the equivalent events (few: n shown).
  - {name: b_moment, type: b_value, events: raw, magnitude: moment}
  - {name: b_plus, type: b_value, events: raw, method: b_positive}
  - {name: b_plus_moment, type: b_value, events: raw, magnitude: moment, method: b_positive}
  - {name: b_eq, type: b_value, events: clustered, min_events: 3}
  - {name: fmd, type: fmd_figure, b_value: b_raw, title: "Example 2: FMD of the raw events"}
  - {name: corr, type: correlation_figure, d_value: D_raw, title: "Example 2: correlation integral of the raw events"}
  - {name: density, type: density_figure, title: "Example 2: failure density of the main fracture and the fluid pressure"}
  - {name: map, type: fracture_map_figure, events: raw, title: "Example 2: raw events over sigma_1 (size ~ log energy)"}
