# crackle post --catalog ../shared/data/field/ToC2ME_Eaton2018_SRL.csv \
#   --pipeline docs/field/toc2me_post.yaml --out docs/figures/toc2me
# The ToC2ME catalogue (Eaton et al. 2018) as a user's field data: see docs/field-data.md.
catalog:
  datetime: [Year, Month, Day, Hour, minute, second]
  x: Easting (m)
  y: Northing (m)
  z: TVD (m)
  magnitude: MW
  # The archive notes known duplicates; no two rows repeat the time and place exactly (the
  # closest pair in time is 3.26 s apart), so candidates are events within 5 s and 50 m of an
  # earlier one: counted and listed in summary.json, kept in the statistics.
  duplicate_time: 5 s
  duplicate_distance: 50 m
post:
  - {name: b_maxc, type: b_value, bin: 0.1, mc: maxc, method: utsu}
  - {name: b_maxc02, type: b_value, bin: 0.1, mc: maxc, mc_correction: 0.2, method: utsu}
  - {name: b_mbs, type: b_value, bin: 0.1, mc: mbs, method: utsu}
  - {name: b_gft, type: b_value, bin: 0.1, mc: gft, method: tinti_mulargia}
  - {name: d_value, type: d_value}
  - {name: fmd, type: fmd_figure, b_value: b_maxc, file: toc2me_fmd.png, title: "ToC2ME (Eaton et al. 2018): FMD, MW"}
  - {name: correlation, type: correlation_figure, d_value: d_value, file: toc2me_correlation.png,
     title: "ToC2ME: correlation integral, 3-D hypocentres"}
  - {name: density, type: density_figure, file: toc2me_density.png, title: "ToC2ME: density of events in time"}
  - {name: map, type: fracture_map_figure, file: toc2me_map.png, title: "ToC2ME: epicentres (size ~ log energy)"}
