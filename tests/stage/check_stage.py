"""Checks a stage run (a well with perforation clusters) against the model's closed forms.

usage: check_stage.py OUT [--run CRACKLE SCENE] [--set K=V]... [--even TOL] [--hand TOL]
                       [--uneven MIN] [--balance TOL] [--events]

OUT is the run folder; with --run, `crackle run SCENE --out OUT` (with each --set) makes it first. --even TOL: every cluster's share of the injected volume within TOL
(relative) of 1/k. --hand TOL: on every row of fluid_pressure.csv with fluid moving, each
cluster's rate equals the perforation balance solved by hand from the wellbore and inlet
pressures written beside it, Q_i = sign(p_w - p_i) sqrt(|p_w - p_i| / c_i) with c_i from
summary.json, within TOL of the stage's rate, and the rates sum to the stage's. --uneven MIN: the
shares differ by at least MIN (what the --hand case must show to test anything). --balance TOL:
the volume balance error at most TOL. --events: events.csv has a cluster column naming a
cluster or none on every row, and at least one event of a cluster. --post CRACKLE PIPELINE: `crackle
post` with a pipeline whose entries filter by cluster: each entry's population is the number of
rows of events.csv of its clusters. --shadowed CLUSTER: that cluster took less fluid than each
other one and its fracture is the shortest (the others' stress shadow)."""
import argparse
import csv
import json
import math
import os
import subprocess
import sys

ap = argparse.ArgumentParser()
ap.add_argument("out")
ap.add_argument("--run", nargs=2, metavar=("CRACKLE", "SCENE"))
ap.add_argument("--set", action="append", default=[])
ap.add_argument("--even", type=float)
ap.add_argument("--hand", type=float)
ap.add_argument("--uneven", type=float)
ap.add_argument("--balance", type=float)
ap.add_argument("--events", action="store_true")
ap.add_argument("--shadowed", metavar="CLUSTER")
ap.add_argument("--post", nargs=2, metavar=("CRACKLE", "PIPELINE"))
a = ap.parse_args()

if a.run:
    cmd = [a.run[0], "run", a.run[1], "--out", a.out, "--quiet"] + ["--set=" + x for x in a.set]
    print("$ " + " ".join(cmd))
    if subprocess.run(cmd).returncode != 0:
        sys.exit("FAIL: the run did not finish")
summary = json.load(open(os.path.join(a.out, "summary.json")))
fluid = summary["fluid"]
clusters = fluid["clusters"]
names = [c["name"] for c in clusters]
shares = [c["share"] for c in clusters]
failures = []
print("clusters:", ", ".join("%s %.4f" % (n, s) for n, s in zip(names, shares)))
print("volume balance error:", fluid["volume_balance_error"])

if a.even is not None:
    for n, s in zip(names, shares):
        if abs(s * len(shares) - 1.0) > a.even:
            failures.append("%s takes %.4f of the volume, not 1/%d within %g" % (n, s, len(shares), a.even))
if a.uneven is not None and max(shares) - min(shares) < a.uneven:
    failures.append("the shares differ by %.4f, less than %g: nothing to test" % (max(shares) - min(shares), a.uneven))
if a.balance is not None and not fluid["volume_balance_error"] <= a.balance:
    failures.append("volume balance error %s above %g" % (fluid["volume_balance_error"], a.balance))
if a.hand is not None:
    rows = list(csv.DictReader(open(os.path.join(a.out, "fluid_pressure.csv"))))
    checked = 0
    for r in rows:
        Q = float(r["rate_m2_s"])
        if Q <= 0.0:
            continue
        pw = float(r["pressure_Pa"])
        total = 0.0
        for c in clusters:
            p = float(r["pressure_%s_Pa" % c["name"]])
            q = float(r["rate_%s_m2_s" % c["name"]])
            hand = math.copysign(math.sqrt(abs(pw - p) / c["perforation_friction_Pa_s2_m4"]), pw - p)
            total += q
            if abs(q - hand) > a.hand * Q:
                failures.append("t = %s s: %s takes %.6g m^2/s, the balance by hand %.6g" % (r["time_s"], c["name"], q, hand))
        if abs(total - Q) > 1e-9 * Q:
            failures.append("t = %s s: the clusters take %.12g m^2/s of %.12g" % (r["time_s"], total, Q))
        checked += 1
    print("rows checked by hand:", checked)
    if checked < 10:
        failures.append("only %d rows with fluid moving" % checked)
if a.events:
    with open(os.path.join(a.out, "events.csv")) as f:
        rows = list(csv.DictReader(f))
    if not rows or "cluster" not in rows[0]:
        failures.append("events.csv has no cluster column (or no events)")
    else:
        seen = {}
        for r in rows:
            seen[r["cluster"]] = seen.get(r["cluster"], 0) + 1
        print("events by cluster:", seen)
        unknown = set(seen) - set(names) - {"none"}
        if unknown:
            failures.append("events of unknown clusters: %s" % sorted(unknown))
        if not any(n in seen for n in names):
            failures.append("no event of any cluster")
if a.shadowed:
    lengths = {c["name"]: c["fracture_length_m"] for c in clusters}
    print("fracture lengths:", ", ".join("%s %.2f m" % (n, lengths[n]) for n in names))
    mine = next(c for c in clusters if c["name"] == a.shadowed)
    for c in clusters:
        if c is mine:
            continue
        if not mine["share"] < c["share"]:
            failures.append("%s takes %.4f, not less than %s's %.4f" % (a.shadowed, mine["share"], c["name"], c["share"]))
        if not mine["fracture_length_m"] < c["fracture_length_m"]:
            failures.append("%s's fracture (%.2f m) is not shorter than %s's (%.2f m)" % (
                a.shadowed, mine["fracture_length_m"], c["name"], c["fracture_length_m"]))
if a.post:
    post_dir = os.path.join(a.out, "post")
    if subprocess.run([a.post[0], "post", a.out, "--pipeline", a.post[1], "--out", post_dir]).returncode != 0:
        failures.append("crackle post failed")
    else:
        def clusters_in(path):
            with open(path) as f:
                return [r["cluster"] for r in csv.DictReader(f)]
        raw = clusters_in(os.path.join(a.out, "events.csv"))
        entries = json.load(open(os.path.join(post_dir, "summary.json")))["post"]
        for name, entry in entries.items():
            if "population" not in entry or "cluster" not in entry["population"].get("filter", {}):
                continue
            kept = entry["population"]["filter"]["cluster"]
            # Equivalent events carry the cluster most of their raw events carry.
            rows = clusters_in(os.path.join(post_dir, "clustered_events.csv")) \
                if entry["population"]["source"] == "clustered" else raw
            clusters_of_rows = rows
            want = sum(1 for c in clusters_of_rows if c in kept)
            got = entry["population"]["events"]
            print("%s: %d events of %s (rows of its catalogue: %d)" % (name, got, kept, want))
            if got != want or want == 0:
                failures.append("%s keeps %d events of %s, events.csv has %d" % (name, got, kept, want))
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
