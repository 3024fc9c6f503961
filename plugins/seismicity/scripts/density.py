"""Density of failure times with the dividing minima, and the fluid pressure when known."""
import csv

from crackle_plot import start, save

data, png, plt = start("density.py INPUT.json OUTPUT.png")
import numpy as np

t = np.asarray(data["t"], float)
span = np.nanmax(np.abs(t)) if t.size else 1.0
scale, unit = (1e3, "ms") if span < 1.0 else ((1.0 / 86400, "days") if span > 2 * 86400 else (1.0, "s"))
fig, ax = plt.subplots(figsize=(7, 4.5))
ax.plot(t * scale, np.asarray(data["density"]) / scale, color="tab:green", label="density of failures")
times = np.asarray(data["times"], float)
ax.plot(times * scale, np.zeros_like(times), "|", ms=12, color="k", label="breaks (%d)" % times.size)
for i, m in enumerate(data["minima"]):
    ax.axvline(m * scale, color="tab:red", ls="--", lw=0.6 if len(data["minima"]) > 20 else 1.2,
               label="dividing minima (%d)" % len(data["minima"]) if i == 0 else None)
ax.set_xlabel("time (%s)" % unit)
ax.set_ylabel("density (1/%s)" % unit)
if "pressure_csv" in data:
    with open(data["pressure_csv"]) as f:
        rows = [r for r in csv.DictReader(f)]
    tp = np.array([float(r["time_s"]) for r in rows])
    p = np.array([float(r["pressure_Pa"]) for r in rows])
    ax2 = ax.twinx()
    ax2.plot(tp * scale, p / 1e6, color="tab:blue", lw=1, label="fluid pressure")
    ax2.set_ylabel("fluid pressure (MPa)", color="tab:blue")
title = "fracture %d" % data["fracture"] if data["fracture"] >= 0 else "all events"
ax.set_title(data.get("title") or "Failure density, " + title)
ax.legend(fontsize=8, loc="upper left")
save(fig, png)
