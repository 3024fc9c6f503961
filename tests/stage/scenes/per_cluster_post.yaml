# A pipeline per cluster (tests/stage): the D-value's population of each cluster's events and
# of those no cluster's fluid reached, by the filter `cluster`.
- {name: D_west, type: d_value, events: raw, min_pairs: 1, filter: {cluster: [west]}}
- {name: D_east, type: d_value, events: raw, min_pairs: 1, filter: {cluster: [east]}}
- {name: D_both, type: d_value, events: raw, min_pairs: 1, filter: {cluster: [west, east, none]}}
