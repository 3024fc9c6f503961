#!/usr/bin/python3
"""The seed's statistics against resolution: a `crackle sweep` of a hydraulic-fracturing scene
over element sizes (configs/sweeps/example*_h.yaml) -> one table row per variant and one figure
of b, D, the equivalent events' speeds and the breakdown pressure against the element size at
the hole, each with the wall time on a second axis (docs/hydrofrac.md, "Against resolution").

    /usr/bin/python3 scripts/hydrofrac_study.py SWEEP_OUT [--figure PNG] [--csv CSV]

Reads SWEEP_OUT/sweep.csv and each SWEEP_OUT/variant_<k>/summary.json: every b_value and
d_value entry of the scene's pipeline by its name (raw or equivalent events, energy or moment
magnitudes: the population each recorded), the equivalent events' speeds and the breakdown.
Prints the table as Markdown; a column a variant cannot fill (a run that failed, an entry
with too few events) says why in the table."""
import argparse
import csv
import json
import math
import os
import sys


def length(text):
    """'2.83 mm' -> 0.00283 (m); None for a value that is no length ('3 ms', '0.5')."""
    value, _, unit = text.strip().partition(" ")
    scale = {"m": 1.0, "mm": 1e-3, "cm": 1e-2, "um": 1e-6}.get(unit.strip())
    return None if scale is None else float(value) * scale


def read_variants(out):
    with open(os.path.join(out, "sweep.csv"), newline="") as f:
        table = list(csv.DictReader(f))
    if not table:
        sys.exit("%s/sweep.csv has no variants" % out)
    keys = [k for k in table[0] if k not in ("variant", "status", "steps", "dt_s", "triangles", "crack_elements",
                                             "wall_time_s", "simulated_time_s")]
    rows = []
    for r in table:
        path = os.path.join(out, "variant_%s" % r["variant"], "summary.json")
        summary = json.load(open(path)) if r["status"] == "ok" and os.path.exists(path) else None
        sizes = [length(r[k]) for k in keys]  # the element sizes swept: the first is the hole's
        rows.append({"csv": r, "summary": summary, "sizes": [v for v in sizes if v is not None]})
    return keys, rows


def entries(summary, kind):
    """The pipeline's results of one type, by name, in the pipeline's order."""
    post = summary.get("post", {}) if summary else {}
    return [(name, v) for name, v in post.items() if isinstance(v, dict) and v.get("type") == kind]


def reason(error):
    """An entry's error without the scene's place ('FILE:LINE:COL: error: ')."""
    return str(error).split(" error: ", 1)[-1]


def statistics(row):
    s = row["summary"]
    out = {"h_hole_mm": 1e3 * row["sizes"][0], "h_far_mm": 1e3 * row["sizes"][-1], "status": row["csv"]["status"]}
    if s is None:
        return out
    out.update(triangles=s["counts"]["triangles"], steps=s["steps"], wall_s=s["wall_time_s"],
               triangle_steps=s["counts"]["triangles"] * s["steps"], raw=s["events"]["raw"],
               clustered=s["events"]["clustered"], breakdown_MPa=s.get("fluid", {}).get("breakdown_pressure_Pa",
                                                                                        math.nan) / 1e6)
    for name, v in entries(s, "b_value"):
        pop = v.get("population", {})
        label = "%s (%s, %s)" % (name, pop.get("source", "raw"), pop.get("magnitude", "energy"))
        if "b" not in v:
            out["b: " + label] = "(error: %s)" % reason(v.get("error"))
        elif v.get("method") == "b_positive":  # insensitive to Mc: its differences, not Mc, count
            out["b: " + label] = BPositive(v["b"], v["sigma_b"], v["min_difference"], v["differences"])
        else:
            out["b: " + label] = (v["b"], v["sigma_b"], v["mc"], v["n"])
    for name, v in entries(s, "d_value"):
        out["D: " + name] = (v["D"], v["r_min"], v["r_max"], v["r2"]) if "D" in v else "(error: %s)" % reason(v.get("error"))
    for name, v in entries(s, "equivalent_events"):
        out["speeds_m_s"] = v.get("speeds_m_s", [])
    return out


class BPositive(tuple):
    """b-positive's b, sigma_b, dMc and the number of differences it used."""

    def __new__(cls, b, sigma, dmc, n):
        return super().__new__(cls, (b, sigma, dmc, n))


def cell(v):
    if isinstance(v, BPositive):
        return "%.2f +- %.2f (b+, dMc %.2f, %d differences)" % v
    if isinstance(v, tuple) and len(v) == 4 and isinstance(v[3], int):  # b, sigma_b, Mc, n
        return "%.2f +- %.2f (Mc %.1f, %d)" % v
    if isinstance(v, tuple):  # D, r_min, r_max, r^2
        return "%.2f (%.1f-%.1f mm, r^2 %.2f)" % (v[0], 1e3 * v[1], 1e3 * v[2], v[3])
    if isinstance(v, list):
        return ", ".join("%.0f" % x for x in v)
    if isinstance(v, float):
        return "%.4g" % v
    return str(v)


def table(stats):
    columns = []
    for s in stats:
        columns += [k for k in s if k not in columns]
    lines = ["| " + " | ".join(columns) + " |", "|" + " --- |" * len(columns)]
    for s in stats:
        lines.append("| " + " | ".join(cell(s.get(k, "")) for k in columns) + " |")
    return "\n".join(lines), columns


def figure(stats, path, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    done = [s for s in stats if "wall_s" in s]
    h = [s["h_hole_mm"] for s in done]
    fig, axes = plt.subplots(2, 2, figsize=(10, 7.5))
    panels = [("b-value", [k for k in done[0] if k.startswith("b: ")]), ("D-value", [k for k in done[0] if k.startswith("D: ")]),
              ("speed (m/s)", ["speeds_m_s"]), ("breakdown pressure (MPa)", ["breakdown_MPa"])]
    for ax, (label, keys) in zip(axes.flat, panels):
        for key in keys:
            if key == "speeds_m_s":
                # The first burst, the median of the later ones, and the range of all: the
                # number of equivalent events changes with h, so speed k is no series.
                speeds = [s.get(key, []) for s in done]
                ax.fill_between(h, [min(v) if v else math.nan for v in speeds],
                                [max(v) if v else math.nan for v in speeds], color="C0", alpha=0.15,
                                label="range of all")
                ax.plot(h, [v[0] if v else math.nan for v in speeds], "o-", color="C3", label="first burst")
                ax.plot(h, [sorted(v[1:])[len(v[1:]) // 2] if len(v) > 1 else math.nan for v in speeds], "s--",
                        color="C0", label="median of the later ones")
                continue
            ys = [s[key][0] if isinstance(s.get(key), tuple) else (s[key] if isinstance(s.get(key), float) else math.nan)
                  for s in done]
            if key.startswith("b: ") and all(not isinstance(s.get(key), tuple) or s[key][3] < 10 for s in done):
                continue  # b from fewer than 10 events (the equivalent events): in the table, not drawn
            errors = [s[key][1] if key.startswith("b: ") and isinstance(s.get(key), tuple) else 0.0 for s in done]
            ax.errorbar(h, ys, yerr=errors if key.startswith("b: ") else None, fmt="o-", capsize=3,
                        label=key[3:] if key[:3] in ("b: ", "D: ") else None)
        ax.set_xlabel("element size at the hole (mm)")
        ax.set_ylabel(label)
        ax.invert_xaxis()  # finer to the right
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7, loc="best", framealpha=0.7)
        wall = ax.twinx()
        wall.plot(h, [s["wall_s"] for s in done], "s:", color="grey")
        wall.set_ylabel("wall time (s, grey)", color="grey")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("--figure")
    ap.add_argument("--csv")
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    keys, rows = read_variants(a.out)
    stats = [statistics(r) for r in rows]
    text, columns = table(stats)
    print(text)
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(columns)
            for s in stats:
                w.writerow([cell(s.get(k, "")) for k in columns])
    if a.figure:
        figure(stats, a.figure, a.title or os.path.basename(os.path.normpath(a.out)))


if __name__ == "__main__":
    main()
