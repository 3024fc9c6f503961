# A pipeline per cluster (tests/stage): the D-value's population of each cluster's events and
# of those no cluster's fluid reached, by the filter `cluster`; and the equivalent events of one
# cluster (each carries the cluster most of its raw events carry).
- {name: D_west, type: d_value, events: raw, min_pairs: 1, filter: {cluster: [west]}}
- {name: D_east, type: d_value, events: raw, min_pairs: 1, filter: {cluster: [east]}}
- {name: D_both, type: d_value, events: raw, min_pairs: 1, filter: {cluster: [west, east, none]}}
- {name: fractures, type: spatial_clustering}
- {name: segments, type: kde_temporal_clustering}
- {name: clusters, type: equivalent_events}
- {name: b_eq_west, type: b_value, events: clustered, min_events: 2, filter: {cluster: [west]}}
