#!/usr/bin/python3
"""A scene split across MPI ranks moves exactly as the serial run (docs/mpi.md): run serially and
under `mpirun -np N` for each N given, then compare byte for byte events.csv, and bit for bit every
field of every output in results.h5, the mesh and every series but the energies', and the
geophones' miniSEED traces; the summary's steps, step, counts, events and verification block
exactly; the energies to 1e-12 relative (their sums run in another order).
With --border, a split along the curve must break crack elements that two ranks compute (a
partition border through a crack that breaks); with --contact-border, it must end with active
contact pairs whose slave and face are on two ranks (a border through a contact); with
--wet-border, wet crack elements owned by two ranks or more (a border through the wet fracture).
A scene with contact: the summary's contact block the same, its work to 1e-12; with a fluid: the
summary's fluid block, fluid_pressure.csv and fluid_profile.csv exactly.

usage: same_as_serial.py CRACKLE SCENE WORK_DIR RANKS... [--border] [--contact-border] [--wet-border] [--verification-rel TOL] [--set KEY=VALUE ...]
  RANKS: a count of ranks, split along the curve; with an m (3m), split by METIS; with t and a
  count (2t2), that many OpenMP threads a rank"""
import json
import os
import re
import shutil
import subprocess
import sys

import h5py
import numpy as np

args = sys.argv[1:]
border = "--border" in args
contact_border = "--contact-border" in args
wet_border = "--wet-border" in args
args = [a for a in args if a not in ("--border", "--contact-border", "--wet-border")]
# A monitor whose measure is a sum over the ranks' nodes (wave_speed_probe): its verification
# block to this relative tolerance, not exactly.
verification_rel = None
if "--verification-rel" in args:
    i = args.index("--verification-rel")
    verification_rel = float(args[i + 1])
    del args[i:i + 2]
sets = []
while "--set" in args:
    i = args.index("--set")
    sets += ["--set", args[i + 1]]
    del args[i:i + 2]
crackle, scene, work = args[:3]
ranks = args[3:]
failures = 0
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_rmaps_base_oversubscribe="1")


def check(ok, what):
    global failures
    print(("ok: " if ok else "FAILED: ") + what)
    failures += not ok


def parse(spec):
    """RANKS: a count, 'm' for METIS's split, 't' and a count of OpenMP threads a rank (3m, 2t2)."""
    m = re.fullmatch(r"(\d+)(m?)(?:t(\d+))?", spec)
    return int(m.group(1)), m.group(2) == "m", int(m.group(3) or 1)


def run(out, ranks_=None):
    shutil.rmtree(out, ignore_errors=True)
    cmd = [crackle, "run", scene, "--out", out, "--quiet", "--threads", "1"] + sets
    if ranks_:
        n, metis, threads = parse(ranks_)
        # Open MPI binds a rank to one core unless told not to: threads need the others.
        cmd = ["mpirun", "--oversubscribe"] + (["--bind-to", "none"] if threads > 1 else []) + ["-np", str(n)] + cmd
        cmd[cmd.index("--threads") + 1] = str(threads)
        if metis:
            cmd += ["--partition", "metis"]
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if p.returncode != 0:
        sys.exit(f"FAILED: {' '.join(cmd)} exited {p.returncode}:\n{p.stdout[-2000:]}\n{p.stderr[-2000:]}")
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def same_h5(a, b, what):
    with h5py.File(a) as fa, h5py.File(b) as fb:
        names = []
        fa.visit(names.append)
        for name in names:
            # The energies are sums over the ranks (to rounding); every other series is exact.
            if not isinstance(fa[name], h5py.Dataset) or name == "series/energy":
                continue
            if name not in fb:
                check(False, f"{what}: {name} missing")
                continue
            x, y = fa[name][()], fb[name][()]
            if x.shape != y.shape or not np.array_equal(x, y):
                diff = np.abs(x - y).max() if x.shape == y.shape and x.dtype.kind == "f" else "shape"
                check(False, f"{what}: {name} differs ({diff})")
                return
        check(True, f"{what}: {len(names)} objects of results.h5 bit for bit")


serial_dir = os.path.join(work, "serial")
serial = run(serial_dir)
for n in ranks:
    out = os.path.join(work, f"ranks_{n}")
    split = run(out, n)
    if os.path.exists(os.path.join(serial_dir, "events.csv")):
        with open(os.path.join(serial_dir, "events.csv")) as f:
            ev_serial = f.read()
        with open(os.path.join(out, "events.csv")) as f:
            ev_split = f.read()
        rows = ev_serial.count("\n") - 1
        check(ev_serial == ev_split, f"{n} ranks: events.csv byte for byte ({rows} events)")
    else:  # nothing can break
        check(not os.path.exists(os.path.join(out, "events.csv")), f"{n} ranks: no events.csv, as the serial run")
    for key in ["steps", "dt_s", "stable_dt_s", "counts", "events", "verification", "simulated_time_s"]:
        if key == "verification" and verification_rel is not None:
            a, b = serial[key]["measured"], split[key]["measured"]
            check(abs(a - b) <= verification_rel * abs(a), f"{n} ranks: verification {b} against {a} within "
                  f"{verification_rel} (a sum over the ranks)")
            continue
        check(serial.get(key) == split.get(key), f"{n} ranks: summary {key} {split.get(key)}")
    for key in ["kinetic", "strain"]:
        a, b = serial["energy_J_per_m"][key], split["energy_J_per_m"][key]
        check(abs(a - b) <= 1e-12 * max(abs(a), 1e-300), f"{n} ranks: {key} energy {b} against {a} within 1e-12")
    if "contact" in serial:  # the whole model's contact on every rank alike: the same pairs
        a, b = serial["contact"], split.get("contact", {})
        check(all(a[k] == b.get(k) for k in a if k != "work_J_per_m"), f"{n} ranks: summary contact {b}")
        # A sum over the ranks' nodes, and a difference of large terms once faces part: to 1e-12
        # of the energies at play.
        scale = max(abs(a["work_J_per_m"]), serial["energy_J_per_m"]["kinetic"] + serial["energy_J_per_m"]["strain"])
        check(abs(a["work_J_per_m"] - b["work_J_per_m"]) <= 1e-12 * scale,
              f"{n} ranks: contact work {b['work_J_per_m']} against {a['work_J_per_m']} within 1e-12 of {scale:.3g} J/m")
        if contact_border and not parse(n)[1]:
            across = b.get("active_pairs_across_ranks", 0)
            check(across > 0, f"{n} ranks: {across} active contact pairs across a border")
    if "fluid" in serial:  # the whole model's cavity on every rank alike: the same fluid
        a, b = serial["fluid"], split.get("fluid", {})
        check(all(a[k] == b.get(k) for k in a), f"{n} ranks: summary fluid block exactly ({len(a)} keys)")
        if wet_border:
            by_rank = b.get("wet_elements_by_rank", [])
            check(sum(1 for w in by_rank if w > 0) >= 2, f"{n} ranks: wet elements by rank {by_rank}")
    for name in ["fluid_pressure.csv", "fluid_profile.csv"]:
        if os.path.exists(os.path.join(serial_dir, name)):
            a, b = (os.path.join(d, name) for d in (serial_dir, out))
            check(os.path.exists(b) and open(a, "rb").read() == open(b, "rb").read(), f"{n} ranks: {name} byte for byte")
    r = split.get("ranks", {})
    check(r.get("count") == parse(n)[0], f"{n} ranks: summary ranks.count {r.get('count')}")
    k = r.get("broken_on_borders", 0)
    if border and not parse(n)[1]:  # the curve's borders, which the scene was chosen for
        check(k > 0, f"{n} ranks: {k} broken crack elements computed on two ranks")
    seeds = os.path.join(serial_dir, "geophones")
    for trace in sorted(os.listdir(seeds)) if os.path.isdir(seeds) else []:
        a, b = (os.path.join(d, "geophones", trace) for d in (serial_dir, out))
        check(os.path.exists(b) and open(a, "rb").read() == open(b, "rb").read(), f"{n} ranks: {trace} byte for byte")
    if os.path.exists(os.path.join(serial_dir, "results.h5")):
        same_h5(os.path.join(serial_dir, "results.h5"), os.path.join(out, "results.h5"), f"{n} ranks")
sys.exit(1 if failures else 0)
