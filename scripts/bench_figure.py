#!/usr/bin/python3
"""Scaling figure of `crackle bench --json --size large`: cost per triangle-step against the
number of triangles for each case, and each case's split into stages.

    scripts/bench_figure.py BENCH.json OUT.png
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STAGES = ["bulk", "cracks", "contact", "fluid", "events", "output", "other"]


def main(path, out):
    cases = [c for c in json.load(open(path))["cases"] if c["threads"] == 1]
    names = list(dict.fromkeys(c["name"] for c in cases))
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 5.2))
    for name in names:
        runs = sorted((c for c in cases if c["name"] == name), key=lambda c: c["triangles"])
        n = [c["triangles"] for c in runs]
        left.plot(n, [1e9 / c["best_block_element_steps_per_s"] for c in runs], "o-", label=name + ", fastest block")
        left.plot(n, [1e9 / c["element_steps_per_s"] for c in runs], "x--", color=left.lines[-1].get_color(),
                  label=name + ", whole loop")
    left.set_xscale("log")
    left.set_ylim(bottom=0)
    left.set_xlabel("triangles")
    left.set_ylabel("ns per triangle-step (one thread)")
    left.set_title("cost against size")
    left.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2)
    labels, bottoms = [], []
    for i, c in enumerate(sorted(cases, key=lambda c: (names.index(c["name"]), c["triangles"]))):
        labels.append(f"{c['name']}\n{c['triangles']:.0e}")
        total = c["triangles"] * c["steps"]
        bottom = 0.0
        for k, stage in enumerate(STAGES):
            ns = 1e9 * c["stage_seconds"].get(stage, 0.0) / total
            if ns > 0:
                right.bar(i, ns, bottom=bottom, color=f"C{k}", label=stage if stage not in bottoms else None)
                bottoms.append(stage)
            bottom += ns
    right.set_xticks(range(len(labels)), labels, fontsize=6, rotation=60)
    right.set_ylabel("ns per triangle-step, by stage")
    right.set_title("per-stage split")
    right.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main(*sys.argv[1:3])
