"""Frequency-magnitude distribution: non-cumulative and cumulative counts, GR fit, Mc."""
from crackle_plot import start, save

data, png, plt = start("fmd.py INPUT.json OUTPUT.png")
import numpy as np

b = data["b"]
m = np.asarray(b["fmd"]["magnitude"], float)
n = np.asarray(b["fmd"]["count"], float)
cumulative = np.cumsum(n[::-1])[::-1]
fig, ax = plt.subplots(figsize=(6, 4.5))
ax.semilogy(m[n > 0], n[n > 0], "s", mfc="none", color="0.3", label="non-cumulative")
ax.semilogy(m, cumulative, "o", ms=4, color="tab:blue", label="cumulative N(>=M)")
fit = m >= b["mc"] - 1e-9
ax.semilogy(m[fit], 10 ** (b["a"] - b["b"] * m[fit]), "-", color="tab:red",
            label="GR: b = %.2f +- %.2f (%s)" % (b["b"], b["sigma_b"], b["method"]))
mc_count = cumulative[np.argmin(np.abs(m - b["mc"]))]
ax.semilogy([b["mc"]], [mc_count], "s", ms=10, color="tab:green",
            label="Mc = %.2f (%s)" % (b["mc"], b["mc_method"]))
ax.set_ylim(bottom=0.5)
ax.set_xlabel("magnitude (bin %.2g)" % b["bin"])
ax.set_ylabel("number of events")
ax.set_title(data.get("title") or "Frequency-magnitude distribution, n = %d above Mc" % b["n"])
ax.legend(fontsize=8)
save(fig, png)
