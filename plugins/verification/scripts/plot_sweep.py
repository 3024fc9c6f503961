"""Accuracy against cost of a `crackle sweep`: |error| against wall time, log-log, one line per
combination of the other parameters through the values of the last. Without an error column: wall time of each variant.
usage: plot_sweep.py SWEEP.csv OUTPUT.png [TITLE]"""
import csv
import sys

if len(sys.argv) < 3:
    sys.stderr.write("usage: plot_sweep.py SWEEP.csv OUTPUT.png [TITLE]\n")
    sys.exit(2)
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.stderr.write("plot_sweep.py: matplotlib is missing\n")
    sys.exit(3)

with open(sys.argv[1], newline="") as f:
    rows = list(csv.DictReader(f))
header = list(rows[0].keys()) if rows else []
# Parameter columns lie between 'variant' and 'status'; points are labelled by the last one.
params = header[1:header.index("status")] if "status" in header else []
ok = [r for r in rows if r["status"] == "ok"]

fig, ax = plt.subplots(figsize=(6, 4.5))
if "error" in header:
    # One line per combination of the other parameters, through the values of the last one.
    series = {}
    for r in ok:
        if r["error"]:
            series.setdefault(tuple(r[p] for p in params[:-1]), []).append(r)
    for key, rs in series.items():
        x = [float(r["wall_time_s"]) for r in rs]
        y = [100 * abs(float(r["error"])) for r in rs]
        name = ", ".join("%s = %s" % (p, v) for p, v in zip(params[:-1], key))
        ax.loglog(x, y, "o-", label=name or None)
        for r, xi, yi in zip(rs, x, y):
            ax.annotate(r[params[-1]] if params else "", (xi, yi), textcoords="offset points", xytext=(5, 5),
                        fontsize=8)
    if len(series) > 1:
        ax.legend(fontsize=8)
    quantity = ok[0]["quantity"].replace("_", " ") if ok else "error"
    ax.set_ylabel("|error| of the %s (%%)" % quantity)
    ax.set_xlabel("wall time (s)")
else:
    ax.semilogy(range(len(ok)), [float(r["wall_time_s"]) for r in ok], "o", color="tab:blue")
    ax.set_xticks(range(len(ok)))
    ax.set_xticklabels([", ".join(r[p] for p in params) for r in ok], rotation=30, fontsize=8)
    ax.set_ylabel("wall time (s)")
ax.grid(True, which="both", alpha=0.3)
ax.set_title(sys.argv[3] if len(sys.argv) > 3 else "sweep over " + ", ".join(params))
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=90)
