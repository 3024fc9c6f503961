"""Accuracy against cost of a `crackle sweep`: |error| against wall time, log-log, each point
labelled by its parameter values. Without an error column: wall time of each variant.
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
# Parameter columns lie between 'variant' and 'status'.
params = header[1:header.index("status")] if "status" in header else []
ok = [r for r in rows if r["status"] == "ok"]
label = lambda r: ", ".join(r[p] for p in params)

fig, ax = plt.subplots(figsize=(6, 4.5))
if "error" in header:
    points = [(float(r["wall_time_s"]), abs(float(r["error"])), label(r)) for r in ok if r["error"]]
    ax.loglog([p[0] for p in points], [100 * p[1] for p in points], "o-", color="tab:blue")
    for x, y, text in points:
        ax.annotate(text, (x, 100 * y), textcoords="offset points", xytext=(5, 5), fontsize=8)
    quantity = ok[0]["quantity"].replace("_", " ") if ok else "error"
    ax.set_ylabel("|error| of the %s (%%)" % quantity)
    ax.set_xlabel("wall time (s)")
else:
    ax.semilogy(range(len(ok)), [float(r["wall_time_s"]) for r in ok], "o", color="tab:blue")
    ax.set_xticks(range(len(ok)))
    ax.set_xticklabels([label(r) for r in ok], rotation=30, fontsize=8)
    ax.set_ylabel("wall time (s)")
ax.grid(True, which="both", alpha=0.3)
ax.set_title(sys.argv[3] if len(sys.argv) > 3 else "sweep over " + ", ".join(params))
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=90)
