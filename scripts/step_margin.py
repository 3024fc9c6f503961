#!/usr/bin/python3
"""The true stable step of a scene against crackle's estimate: bisects time.safety (the step as a
fraction of the estimate, which may exceed 1 for this) between a step that runs to the end and
one that a guard stops (exit 3: the energy balance, an inverted triangle, a non-finite velocity,
contact's overrun, the fluid's own check) or that breaks more crack elements than the run at the
lowest safety (by --broken-ratio: an unstable mode of the crack springs grows until it breaks its
elements, which then carry nothing, and the run goes on; fewer is a failure that came late or not
at all). The margin is the largest safety that
runs soundly: the true limit over the estimate (docs/stability.md).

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
ap.add_argument("--timeout-factor", type=float, default=2.0,
                help="a run slower than this x the run at --lo is unsound: it makes fewer steps, unless an "
                     "unstable mode breaks elements (and contact then works on their faces)")
ap.add_argument("--broken-ratio", type=float, default=1.25,
                help="broken more than this x the lowest safety's count + 2, or less than it / this - 2: unsound")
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


def trial(scene, sets, safety, limit=None):
    """Runs the scene at this safety: (runs to the end, what stopped it, steps, wall seconds)."""
    out = Path(tempfile.mkdtemp(prefix="step-margin-"))
    cmd = [a.crackle, "run", scene, "--out", str(out / "run"), "--quiet", "--set", f"time.safety={safety:.6g}",
           "--set", "output.enabled=false", "--set", "post=[]"]
    for s in sets:
        cmd += ["--set", s]
    t0 = time.monotonic()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=limit)
    except subprocess.TimeoutExpired:
        shutil.rmtree(out, ignore_errors=True)
        print(f"  safety {safety:.4g}: stopped after {limit:.0f} s", flush=True)
        return False, f"slower than {a.timeout_factor:g} x the run at safety {a.lo} (elements breaking)", None, limit
    wall = time.monotonic() - t0
    steps = broken = None
    summary = out / "run" / "summary.json"
    if summary.exists():
        data = json.loads(summary.read_text())
        steps, broken = data.get("steps"), data.get("counts", {}).get("broken_crack_elements")
    shutil.rmtree(out, ignore_errors=True)
    if p.returncode not in (0, 1, 3):
        sys.exit(f"step_margin.py: {' '.join(cmd)} exited {p.returncode}:\n{p.stderr}")
    # Exit 1 is a check of the results failing after the run (a probe's): not the run it was.
    cause = "" if p.returncode == 0 else (p.stderr.strip().splitlines() or [f"exit {p.returncode}"])[-1]
    print(f"  safety {safety:.4g}: exit {p.returncode}, {steps} steps, {broken} broken, {wall:.1f} s", flush=True)
    return p.returncode == 0, cause, broken, wall


rows = []
for name, scene in scenes:
    sets = overrides(name)
    ok_lo, cause, reference, lo_wall = trial(scene, sets, a.lo)
    if not ok_lo:
        sys.exit(f"step_margin.py: {name} is stopped at safety {a.lo} already: {cause}")

    def sound(safety):
        ok, c, broken, _ = trial(scene, sets, safety, limit=max(10.0, a.timeout_factor * lo_wall))
        if ok and reference is not None and broken is not None and not (
                reference / a.broken_ratio - 2 <= broken <= a.broken_ratio * reference + 2):
            return False, f"{broken} crack elements broken against {reference} at safety {a.lo}"
        return ok, c

    lo, hi = a.lo, a.hi
    ok_hi, hi_cause = sound(hi)
    if ok_hi:
        lo, hi_cause = hi, ""
    else:
        for _ in range(a.iterations):
            mid = 0.5 * (lo + hi)
            ok, c = sound(mid)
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
