"""Correlation integral C(r) with the fitted scaling range and slope D."""
from crackle_plot import start, save

data, png, plt = start("correlation.py INPUT.json OUTPUT.png")
import numpy as np

d = data["d"]
r = np.asarray(d["curve"]["r"], float)
c = np.asarray(d["curve"]["C"], float)
fig, ax = plt.subplots(figsize=(6, 4.5))
ax.loglog(r[c > 0], c[c > 0], "o", ms=4, color="tab:blue", label="C(r), %d-D, %d events" % (d["dimensions"], d["n_points"]))
fit = (r >= d["r_min"] * (1 - 1e-9)) & (r <= d["r_max"] * (1 + 1e-9))
ax.loglog(r[fit], 10 ** (d["intercept"] + d["D"] * np.log10(r[fit])), "-", color="tab:red", lw=2,
          label="D = %.3f, r^2 = %.3f (%s range)" % (d["D"], d["r2"], d["range"]))
for x in (d["r_min"], d["r_max"]):
    ax.axvline(x, color="0.6", ls="--", lw=0.8)
ax.set_xlabel("r (m)")
ax.set_ylabel("C(r)")
ax.set_title(data.get("title") or "Correlation integral")
ax.legend(fontsize=8)
save(fig, png)
