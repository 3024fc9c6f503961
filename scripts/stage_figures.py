#!/usr/bin/python3
"""A stage run's figure (docs/multicluster.md): the wellbore and inlet pressures, each cluster's
rate, the events coloured by cluster, and each cluster's share of the volume and fracture length.

usage: stage_figures.py RUN_DIR OUT.png [--title TEXT]

Reads RUN_DIR/fluid_pressure.csv (rate_<name>_m2_s, pressure_<name>_Pa), events.csv (cluster)
and summary.json (fluid.clusters); writes OUT.png and prints a Markdown table row per cluster."""
import argparse
import csv
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("run")
ap.add_argument("png")
ap.add_argument("--title", default="")
a = ap.parse_args()

summary = json.load(open(os.path.join(a.run, "summary.json")))
clusters = summary["fluid"]["clusters"]
names = [c["name"] for c in clusters]
rows = list(csv.DictReader(open(os.path.join(a.run, "fluid_pressure.csv"))))
t = [float(r["time_s"]) for r in rows]
with open(os.path.join(a.run, "events.csv")) as f:
    events = list(csv.DictReader(f))

fig, ax = plt.subplots(2, 2, figsize=(11, 8))
colour = {n: plt.cm.tab10(i % 10) for i, n in enumerate(names)}
ax[0][0].plot(t, [float(r["pressure_Pa"]) / 1e6 for r in rows], "k", label="wellbore")
for n in names:
    ax[0][0].plot(t, [float(r["pressure_%s_Pa" % n]) / 1e6 for r in rows], color=colour[n], lw=0.8, label=n)
    ax[0][1].plot(t, [float(r["rate_%s_m2_s" % n]) * 1e3 for r in rows], color=colour[n], lw=0.8, label=n)
ax[0][0].set(xlabel="time (s)", ylabel="pressure (MPa)", title="wellbore and inlet pressures")
ax[0][1].set(xlabel="time (s)", ylabel="rate (10$^{-3}$ m$^2$/s)", title="each cluster's rate")
ax[0][0].legend(fontsize=7)
ax[0][1].legend(fontsize=7)
for n in names + ["none"]:
    ev = [e for e in events if e.get("cluster") == n]
    if ev:
        ax[1][0].scatter([float(e["x_m"]) for e in ev], [float(e["y_m"]) for e in ev], s=8,
                         color=colour.get(n, (0.6, 0.6, 0.6, 1)), label="%s (%d)" % (n, len(ev)))
ax[1][0].set(xlabel="x (m)", ylabel="y (m)", title="events by cluster (%d)" % len(events))
ax[1][0].set_aspect("equal", adjustable="datalim")
ax[1][0].legend(fontsize=7)
x = range(len(names))
ax[1][1].bar([i - 0.2 for i in x], [c["share"] for c in clusters], 0.4, label="share of the volume")
ax2 = ax[1][1].twinx()
ax2.bar([i + 0.2 for i in x], [c["fracture_length_m"] for c in clusters], 0.4, color="tab:orange",
        label="wet fracture length (m)")
ax[1][1].set_xticks(list(x), names)
ax[1][1].set(ylabel="share of the volume", title="what each cluster took")
ax2.set_ylabel("wet fracture length (m)")
ax[1][1].legend(loc="upper left", fontsize=7)
ax2.legend(loc="upper right", fontsize=7)
fig.suptitle(a.title)
fig.tight_layout()
fig.savefig(a.png, dpi=110)
counts = {}
for e in events:
    counts[e.get("cluster", "none")] = counts.get(e.get("cluster", "none"), 0) + 1
for c in clusters:
    print("| %s | %.3f | %.3g | %.2f | %.1f | %d |" % (c["name"], c["share"], c["max_rate_m2_s"], c["fracture_length_m"],
                                                   c["final_pressure_Pa"] / 1e6, counts.get(c["name"], 0)))
print("| none | | | | | %d |" % counts.get("none", 0))
