"""The main hydraulic fracture of a run: the largest set of broken intact-rock crack elements
connected through shared mesh vertices (events.csv's vertex_1, vertex_2), and the angle of its
principal axis (length-weighted) from vertical. Exits 1 when that angle exceeds the bound.
usage: main_fracture.py EVENTS.csv MAX_DEGREES MIN_ELEMENTS"""
import csv
import math
import sys

import numpy as np

events, bound, least = sys.argv[1], float(sys.argv[2]), int(sys.argv[3])
rows = [r for r in csv.DictReader(open(events)) if r["interface"] == "intact_rock"]
parent = {}


def find(a):
    while parent.setdefault(a, a) != a:
        parent[a] = parent[parent[a]]
        a = parent[a]
    return a


for r in rows:
    a, b = find(r["vertex_1"]), find(r["vertex_2"])
    if a != b:
        parent[a] = b
clusters = {}
for r in rows:
    clusters.setdefault(find(r["vertex_1"]), []).append(r)
main = max(clusters.values(), key=len)
xy = np.array([[float(r["x_m"]), float(r["y_m"])] for r in main])
w = np.array([float(r["length_m"]) for r in main])
d = xy - (xy * w[:, None]).sum(0) / w.sum()
axis = np.linalg.eigh((d * w[:, None]).T @ d)[1][:, 1]
angle = math.degrees(math.atan2(abs(axis[0]), abs(axis[1])))
print("main fracture: %d of %d broken intact-rock elements, from y = %.3f to %.3f m, %.1f deg from vertical"
      % (len(main), len(rows), xy[:, 1].min(), xy[:, 1].max(), angle))
if len(main) < least or angle > bound:
    sys.exit("main fracture: %d elements (at least %d asked), %.1f deg from vertical (at most %.0f asked)"
             % (len(main), least, angle, bound))
