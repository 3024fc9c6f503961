"""One case of the stability suite: runs `crackle run SCENE --out OUT [--set ...]` and checks
what a researcher relies on when a run ends.

Exit 0 expected (the default): no non-finite number in summary.json (nlohmann writes NaN and
infinity as null) nor in any dataset of results.h5; no triangle inverted at any output step (the
signed area of every triangle, from mesh/nodes + steps/*/displacement, stays positive); and with
--max-residual, summary.json's energy_balance.max_relative_residual at most that bound.
--expect-exit 3 with --expect REGEX: the run is stopped by a guard whose message matches REGEX.
Prints the measured numbers (steps, wall time, residual, smallest area ratio) for docs/stability.md.

usage: run_case.py CRACKLE SCENE OUT [--set K=V]... [--expect-exit N] [--expect REGEX]
                   [--max-residual X] [--min-area-ratio X] [--max-final-energy J] [--allow-null summary.PATH]..."""
import argparse
import json
import math
import re
import shutil
import subprocess
import sys
import time

import h5py
import numpy as np

ap = argparse.ArgumentParser()
ap.add_argument("crackle")
ap.add_argument("scene")
ap.add_argument("out")
ap.add_argument("--set", action="append", default=[])
ap.add_argument("--expect-exit", type=int, default=0)
ap.add_argument("--expect", default=None)
ap.add_argument("--max-residual", type=float, default=None)
ap.add_argument("--min-area-ratio", type=float, default=0.0)
ap.add_argument("--max-final-energy", type=float, default=None)  # kinetic + strain at the end, J/m
# A null that a plugin writes on purpose ("not applicable", e.g. the injection's volume balance
# under pressure control); nlohmann writes NaN and infinity as null too, so only these paths
# may hold one.
ap.add_argument("--allow-null", action="append", default=[])
a = ap.parse_args()

failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL: " + msg)


shutil.rmtree(a.out, ignore_errors=True)
shutil.rmtree(a.out + ".partial", ignore_errors=True)
cmd = [a.crackle, "run", a.scene, "--out", a.out, "--quiet"]
for s in a.set:
    cmd += ["--set", s]
start = time.monotonic()
run = subprocess.run(cmd, capture_output=True, text=True)
wall = time.monotonic() - start
text = run.stdout + run.stderr
print("$ " + " ".join(cmd))
print("exit %d after %.2f s" % (run.returncode, wall))
if run.returncode != a.expect_exit:
    fail("exit status %d, expected %d\n%s" % (run.returncode, a.expect_exit, text))
if a.expect and not re.search(a.expect, text):
    fail("output does not match '%s':\n%s" % (a.expect, text))
if a.expect_exit != 0 or failures:
    print(text.strip())
    sys.exit(1 if failures else 0)


def nonfinite(node, path):
    """Paths of the null or non-finite numbers of a JSON tree."""
    if node is None:
        return [path]
    if isinstance(node, float):
        return [] if math.isfinite(node) else [path]
    if isinstance(node, dict):
        return [p for k, v in node.items() for p in nonfinite(v, path + "." + k)]
    if isinstance(node, list):
        return [p for i, v in enumerate(node) for p in nonfinite(v, "%s[%d]" % (path, i))]
    return []


summary = json.load(open(a.out + "/summary.json"))
bad = [p for p in nonfinite(summary, "summary") if p not in a.allow_null]
if bad:
    fail("non-finite values in summary.json: " + ", ".join(bad[:10]))
print("steps %d, dt %.3g s, simulated %.3g s, broken %d of %d crack elements"
      % (summary["steps"], summary["dt_s"], summary["simulated_time_s"],
         summary["counts"]["broken_crack_elements"], summary["counts"]["crack_elements"]))

with h5py.File(a.out + "/results.h5", "r") as f:
    datasets = []
    f.visititems(lambda name, obj: datasets.append(name) if isinstance(obj, h5py.Dataset) else None)
    for name in datasets:
        d = f[name][()]
        if np.issubdtype(d.dtype, np.floating) and not np.all(np.isfinite(d)):
            fail("non-finite values in results.h5 %s" % name)
    X = f["mesh/nodes"][()][:, :2]
    tri = f["mesh/triangles"][()].astype(int)

    def areas(x):
        p0, p1, p2 = x[tri[:, 0]], x[tri[:, 1]], x[tri[:, 2]]
        return 0.5 * ((p1[:, 0] - p0[:, 0]) * (p2[:, 1] - p0[:, 1]) - (p2[:, 0] - p0[:, 0]) * (p1[:, 1] - p0[:, 1]))

    a0 = areas(X)
    smallest, where = math.inf, ""
    for key in sorted(f["steps"].keys(), key=int):
        u = f["steps/%s/displacement" % key][()][:, :2]
        ratio = areas(X + u) / a0
        k = int(np.argmin(ratio))
        if ratio[k] < smallest:
            smallest, where = float(ratio[k]), "triangle %d at output step %s (t = %.4g s)" % (
                k, key, f["steps/" + key].attrs["time"])
    print("smallest area ratio A/A0 %.4g (%s), over %d outputs" % (smallest, where, len(f["steps"])))
    if not smallest > a.min_area_ratio:
        fail("triangle area ratio %.4g at %s, at most %g" % (smallest, where, a.min_area_ratio))

if a.max_final_energy is not None:
    e = summary["energy_J_per_m"]["kinetic"] + summary["energy_J_per_m"]["strain"]
    print("final kinetic + strain energy %.4g J/m (bound %g)" % (e, a.max_final_energy))
    if not e <= a.max_final_energy:
        fail("final kinetic + strain energy %.4g J/m above %g" % (e, a.max_final_energy))

if a.max_residual is not None:
    eb = summary.get("energy_balance")
    if eb is None:
        fail("summary.json has no energy_balance")
    else:
        r = eb["max_relative_residual"]
        print("energy balance: max relative residual %.3g (bound %g), %d checks, scale %.4g J/m"
              % (r, a.max_residual, eb["checks"], eb["scale_J_per_m"]))
        if not r <= a.max_residual:
            fail("energy_balance.max_relative_residual %.4g above %g" % (r, a.max_residual))
sys.exit(1 if failures else 0)
