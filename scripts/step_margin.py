#!/usr/bin/python3
"""The true stable step of a scene against crackle's estimate: bisects time.safety (the step as a
fraction of the estimate, which may exceed 1 for this) between a step that runs to the end and
one that a guard stops (exit 3: the energy balance, an inverted triangle, a non-finite velocity,
contact's overrun, the fluid's own check). The margin is the largest safety that runs: the true
limit over the estimate (docs/stability.md).

usage: step_margin.py CRACKLE SCENE [--set K=V]... [--lo 0.5] [--hi 2.0] [--iterations 6] [--csv FILE]
       (several scenes: --scene NAME=SCENE repeated, each with its own --set NAME:K=V)"""
import argparse
import json
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ap = argparse.ArgumentParser()
ap.add_argument("crackle")
ap.add_argument("scene", nargs="?")
ap.add_argument("--scene", dest="scenes", action="append", default=[], help="NAME=SCENE")
ap.add_argument("--set", action="append", default=[], help="K=V, or NAME:K=V for one of --scene")
ap.add_argument("--lo", type=float, default=0.5)
ap.add_argument("--hi", type=float, default=2.0)
ap.add_argument("--iterations", type=int, default=6)
ap.add_argument("--csv", default=None)
a = ap.parse_args()

scenes = [s.split("=", 1) for s in a.scenes] + ([[Path(a.scene).stem, a.scene]] if a.scene else [])
if not scenes:
    sys.exit("step_margin.py: give a SCENE or --scene NAME=SCENE")


def overrides(name):
    out = []
    for s in a.set:
        head, _, rest = s.partition(":")
        if rest and "=" not in head:
            if head == name:
                out.append(rest)
        else:
            out.append(s)
    return out


def trial(scene, sets, safety):
    """Runs the scene at this safety: (runs to the end, what stopped it, steps, wall seconds)."""
    out = Path(tempfile.mkdtemp(prefix="step-margin-"))
    cmd = [a.crackle, "run", scene, "--out", str(out / "run"), "--quiet", "--set", f"time.safety={safety:.6g}",
           "--set", "output.enabled=false", "--set", "post=[]"]
    for s in sets:
        cmd += ["--set", s]
    t0 = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.monotonic() - t0
    steps = None
    summary = out / "run" / "summary.json"
    if summary.exists():
        steps = json.loads(summary.read_text()).get("steps")
    shutil.rmtree(out, ignore_errors=True)
    if p.returncode not in (0, 3):
        sys.exit(f"step_margin.py: {' '.join(cmd)} exited {p.returncode}:\n{p.stderr}")
    cause = "" if p.returncode == 0 else (p.stderr.strip().splitlines() or ["exit 3"])[-1]
    return p.returncode == 0, cause, steps, wall


rows = []
for name, scene in scenes:
    sets = overrides(name)
    ok_lo, cause, _, _ = trial(scene, sets, a.lo)
    if not ok_lo:
        sys.exit(f"step_margin.py: {name} is stopped at safety {a.lo} already: {cause}")
    lo, hi = a.lo, a.hi
    ok_hi, hi_cause, _, _ = trial(scene, sets, hi)
    if ok_hi:
        lo, hi_cause = hi, ""
    else:
        for _ in range(a.iterations):
            mid = 0.5 * (lo + hi)
            ok, c, _, _ = trial(scene, sets, mid)
            if ok:
                lo = mid
            else:
                hi, hi_cause = mid, c
    row = {"case": name, "scene": scene, "set": " ".join(sets), "runs_at": lo, "stopped_at": hi if not ok_hi else None,
           "stopped_by": hi_cause}
    rows.append(row)
    bound = f"< {hi:.3g}" if not ok_hi else f">= {a.hi:g} (runs at the top of the range)"
    print(f"{name}: runs at safety {lo:.3g}, stopped at {bound}: {hi_cause}", flush=True)

if a.csv:
    import csv

    with open(a.csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
