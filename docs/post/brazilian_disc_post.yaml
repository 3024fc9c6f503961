# The seed's clustering pipeline on the Brazilian disc (configs/brazilian_disc.yaml):
#   crackle run configs/brazilian_disc.yaml --out out/brazilian_disc
#   crackle post out/brazilian_disc --pipeline docs/post/brazilian_disc_post.yaml \
#     --out docs/figures/brazilian_disc
# See docs/microseismicity.md.
post:
  - {name: fractures, type: spatial_clustering}
  - {name: segments, type: kde_temporal_clustering}
  - {name: clusters, type: equivalent_events}
  - {name: b_raw, type: b_value, events: raw}
  - {name: D_raw, type: d_value, events: raw}
  - {name: density, type: density_figure, title: "Brazilian disc: failure density of the main fracture"}
  - {name: map, type: fracture_map_figure, events: raw, title: "Brazilian disc: raw events (size ~ log energy)"}
  - {name: fmd, type: fmd_figure, b_value: b_raw, title: "Brazilian disc: FMD of the raw events"}
