#!/usr/bin/python3
"""Checkpoint and restart through the command line (docs/geometry-and-output.md, "Checkpoint and
restart"). A run stopped at a step (--stop-after-steps, SIGTERM or SIGINT) and restarted gives
the same events.csv, fluid_pressure.csv and energy.csv byte for byte, the same results.h5 (every
frame's time, the last frame's arrays and the series exactly) and the same summary counts and
energies as the run left alone; a stopped run's files are valid; a restart with another scene
is refused naming what differs.

With CASE fracture_flow the scene's fluid is the `fracture_flow` driver (viscous flow in the
fractures: per-element pressures, the well's, injected volume, sub-step counts travel in the
checkpoint), stopped twice at steps as stop_after_steps, and fluid_profile.csv is compared too.

usage: restart_check.py CRACKLE SCENE WORK_DIR CASE
  CASE: reference (the run left alone, into WORK_DIR/../reference: ctest's fixture that the three
  bit-for-bit cases of the injection driver share, so the suite runs it once), stop_after_steps,
  sigterm, sigint, refusal, fracture_flow (which makes its own reference)
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import time

import h5py
import numpy as np

crackle, scene, work, case = sys.argv[1:5]
# Contact on (broken faces touch), frames often enough that a stop falls between two of them.
SETS = ["--set", "contact.type=penalty_contact", "--set", "output.enabled=true", "--set", "output.every=0.1 ms"]
FLOW = case == "fracture_flow"
if FLOW:
    SETS += ["--set", "fluid.type=fracture_flow", "--set", "fluid.viscosity=1 mPa s"]
BASE = [crackle, "run", scene, "--threads", "1", "--quiet"] + SETS
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(what)


def run(out, *extra, expect=0):
    p = subprocess.run(BASE + ["--out", out] + list(extra), capture_output=True, text=True)
    check(p.returncode == expect, f"crackle run {' '.join(extra)} exits {expect} (got {p.returncode}): {p.stderr.strip()[-400:]}")
    return p


def summary(folder):
    with open(os.path.join(folder, "summary.json")) as f:
        return json.load(f)


def same_bytes(a, b, name):
    with open(os.path.join(a, name), "rb") as fa, open(os.path.join(b, name), "rb") as fb:
        da, db = fa.read(), fb.read()
    check(da == db, f"{name} identical byte for byte ({len(da)} and {len(db)} bytes)")


def same_results(a, b):
    with h5py.File(os.path.join(a, "results.h5"), "r") as fa, h5py.File(os.path.join(b, "results.h5"), "r") as fb:
        na, nb = len(fa["steps"]), len(fb["steps"])
        check(na == nb, f"results.h5 has {na} and {nb} frames")
        times_a = [fa["steps"][str(k)].attrs["time"] for k in range(na)]
        times_b = [fb["steps"][str(k)].attrs["time"] for k in range(min(na, nb))]
        check(times_a[: len(times_b)] == times_b, "results.h5 frames at the same times")
        last = str(min(na, nb) - 1)
        for name, data in fa["steps"][last].items():
            check(np.array_equal(data[()], fb["steps"][last][name][()]), f"last frame's {name} identical")
        for name, data in fa["series"].items():
            check(np.array_equal(data[()], fb["series"][name][()]), f"series {name} identical")


def same_summary(a, b):
    sa, sb = summary(a), summary(b)
    for key in ["steps", "simulated_time_s", "counts", "energy_J_per_m", "events", "event_detector", "fluid",
                "contact", "energy_balance", "post"]:
        check(sa.get(key) == sb.get(key), f"summary.json {key} equal: {sa.get(key)} / {sb.get(key)}")


def same_run(ref, other):
    for name in ["events.csv", "fluid_pressure.csv", "energy.csv"] + (["fluid_profile.csv"] if FLOW else []):
        same_bytes(ref, other, name)
    same_results(ref, other)
    same_summary(ref, other)


def valid_stopped(partial, sig_name):
    s = summary(partial)
    inter = s.get("interrupted", {})
    check(inter.get("signal") == sig_name, f"summary.json marks the run interrupted by {sig_name}: {inter}")
    check(os.path.isfile(os.path.join(partial, "checkpoint.h5")), "the stopped run left checkpoint.h5")
    with h5py.File(os.path.join(partial, "results.h5"), "r") as f:
        n = len(f["steps"])
        t = f["steps"][str(n - 1)].attrs["time"]
        check(t == inter.get("time_s"), f"results.h5 opens; its last frame is at the stop, t = {t}")
    with open(os.path.join(partial, "events.csv")) as f:
        rows = sum(1 for line in f if line.strip()) - 1
    check(rows == s["event_detector"]["events"],
          f"events.csv complete to the stop: {rows} rows, {s['event_detector']['events']} events")
    check(inter.get("step", 0) < s.get("steps", 0) + 1 and 0 < inter.get("step", 0), "stopped before the end")


REF = os.path.join(os.path.dirname(os.path.abspath(work)), "reference")


def make_reference(folder):
    """The run left alone, into folder: it breaks, contact and the fluid take part."""
    shutil.rmtree(folder, ignore_errors=True)
    run(folder)
    s = summary(folder)
    check(s["counts"]["broken_crack_elements"] > 0, f"the reference breaks crack elements ({s['counts']['broken_crack_elements']})")
    check(s.get("contact", {}).get("faces", 0) > 0, f"contact takes part ({s.get('contact')})")
    check(s.get("fluid", {}).get("injected_m2", 0) > 0, "fluid is injected")
    if FLOW:
        f = s["fluid"]
        check(f.get("type") == "fracture_flow" and f.get("flow_cells", 0) > 1 and f.get("flow_substeps", 0) >= s["steps"],
              f"fracture_flow's network grew and sub-cycled: {f.get('flow_cells')} cells, {f.get('flow_substeps')} sub-steps")
    return folder, s["steps"]


def reference():
    """The injection driver's run left alone is the case 'reference' (ctest fixture restart_reference);
    fracture_flow's is made here."""
    if FLOW:
        return make_reference(os.path.join(work, "reference"))
    if not os.path.isfile(os.path.join(REF, "summary.json")):
        sys.exit(f"no reference run in {REF}: run the case 'reference' first (ctest -R restart runs it)")
    return REF, summary(REF)["steps"]


if case == "reference":
    make_reference(REF)
    print(f"{len(failures)} failure(s)")
    sys.exit(1 if failures else 0)

shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)

if case in ("stop_after_steps", "fracture_flow"):
    ref, steps = reference()
    out = os.path.join(work, "stopped")
    # After the breakdown (at 80 % of the run): cracks have broken, contact holds their faces
    # and the fluid has entered them. A multiple of the energy check's interval (100).
    k = int(0.86 * steps) // 100 * 100
    run(out, "--stop-after-steps", str(k), expect=128 + signal.SIGTERM)
    valid_stopped(out + ".partial", "--stop-after-steps")
    s = summary(out + ".partial")
    check(s["interrupted"]["step"] == k, f"stopped at step {k}")
    check(s["event_detector"]["events"] > 0 and s.get("contact", {}).get("faces", 0) > 0,
          f"stopped after breakage: {s['event_detector']['events']} events, contact {s.get('contact')}")
    # Stopped again once restarted, then restarted: two restarts in one run folder.
    run(out, "--restart", out + ".partial", "--stop-after-steps", str(int(0.93 * steps) // 100 * 100),
        expect=128 + signal.SIGTERM)
    run(out, "--restart", out + ".partial")
    check(not os.path.exists(out + ".partial"), "the restarted run's folder was renamed to --out")
    check(not os.path.exists(os.path.join(out, "checkpoint.h5")), "a finished run keeps no checkpoint")
    same_run(ref, out)
elif case in ("sigterm", "sigint"):
    ref, steps = reference()
    out = os.path.join(work, "signalled")
    sig = signal.SIGTERM if case == "sigterm" else signal.SIGINT
    p = subprocess.Popen(BASE + ["--out", out], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    # Once the first events are out the run is under way, and far from its end.
    events = os.path.join(out + ".partial", "events.csv")
    deadline = time.time() + 120
    while time.time() < deadline and p.poll() is None:
        if os.path.exists(events) and sum(1 for _ in open(events)) > 3:  # three events
            break
        time.sleep(0.02)
    p.send_signal(sig)
    _, err = p.communicate(timeout=120)
    check(p.returncode == 128 + sig, f"{case} ends the run with exit {128 + sig} (got {p.returncode}): {err.strip()[-300:]}")
    check("--restart" in err, "the message says how to continue")
    valid_stopped(out + ".partial", signal.Signals(sig).name)
    # Restarted from a copy into another folder: the stopped run's folder is left as it was.
    copy = os.path.join(work, "copy_of_stopped")
    shutil.copytree(out + ".partial", copy)
    other = os.path.join(work, "restarted_elsewhere")
    run(other, "--restart", copy)
    same_run(ref, other)
    run(out, "--restart", out + ".partial")
    same_run(ref, out)
elif case == "refusal":
    out = os.path.join(work, "stopped")
    run(out, "--stop-after-steps", "200", expect=128 + signal.SIGTERM)
    p = run(out, "--restart", out + ".partial", "--set", "loads.0.xx=-5 MPa", expect=2)
    check("checkpoint is of another scene" in p.stderr and "'loads.0.xx'" in p.stderr,
          f"a changed parameter is named: {p.stderr.strip()}")
    p = run(out, "--restart", out + ".partial", "--set", "geometry.mesh.size=25 mm", expect=2)
    check("'geometry.mesh.size'" in p.stderr, f"a changed mesh is named: {p.stderr.strip()}")
    p = run(out, "--restart", work, expect=2)
    check("holds no checkpoint.h5" in p.stderr, f"a folder without a checkpoint is refused: {p.stderr.strip()}")
    # The refusals left the stopped run as it was: it still continues.
    run(out, "--restart", out + ".partial")
else:
    sys.exit(f"unknown case {case}")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
