#!/usr/bin/python3
"""A checkpoint written on N ranks restarts on N ranks bit for bit (docs/mpi.md): a split run
stopped at a step (--stop-after-steps) leaves one checkpoint per rank and exits 143; restarted on
as many ranks it gives the events.csv and energy.csv of the split run left alone byte for byte,
and every dataset of its results.h5 bit for bit; its events.csv is the serial run's too. A
restart on another number of ranks is refused, exit 2, each rank saying why. SIGTERM to mpirun,
which passes it to every rank, stops them all at one step, each writing its checkpoint, and the
restart is again the run left alone's.

usage: restart_on_ranks.py CRACKLE SCENE WORK_DIR RANKS STOP_STEP [--long-end TIME] [--no-sigterm] [--set KEY=VALUE ...]
  --long-end: the end of the run that SIGTERM stops (default 2 ms): long enough that the signal
  finds it stepping; --no-sigterm: the stop and restart only"""
import os
import shutil
import signal
import subprocess
import sys
import time

import h5py
import numpy as np

crackle, scene, work, ranks, stop = sys.argv[1:6]
sets = sys.argv[6:]
long_end = "2 ms"
sigterm = "--no-sigterm" not in sets
sets = [a for a in sets if a != "--no-sigterm"]
if "--long-end" in sets:
    i = sets.index("--long-end")
    long_end = sets[i + 1]
    del sets[i:i + 2]
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_rmaps_base_oversubscribe="1")
failures = 0


def check(ok, what):
    global failures
    print(("ok: " if ok else "FAILED: ") + what)
    failures += not ok


def run(out, np_, *extra):
    cmd = [crackle, "run", scene, "--out", out, "--quiet", "--threads", "1"] + sets + list(extra)
    if np_:
        cmd = ["mpirun", "--oversubscribe", "-np", str(np_)] + cmd
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    wait_for_folder(out + ".partial")
    return p


def wait_for_folder(partial):
    """mpirun returns while the ranks of a job it ended are still going: the next run into their
    folder would find it in use (as it should). Waits, at most 30 s, until its writer is gone."""
    mark = os.path.join(partial, ".crackle-partial")
    end = time.monotonic() + 30
    while os.path.exists(mark) and time.monotonic() < end:
        with open(mark) as f:
            words = f.read().split()
        if len(words) < 2 or not os.path.exists(f"/proc/{words[1]}"):
            return
        time.sleep(0.2)


def read(path):
    with open(path, "rb") as f:
        return f.read()


for d in ["serial", "whole", "stopped", "stopped.partial"]:
    shutil.rmtree(os.path.join(work, d), ignore_errors=True)
serial, whole, stopped = (os.path.join(work, d) for d in ["serial", "whole", "stopped"])
p = run(serial, None)
check(p.returncode == 0, f"the serial run exits 0 ({p.stderr.strip()[-300:]})")
p = run(whole, ranks)
check(p.returncode == 0, f"the run on {ranks} ranks left alone exits 0 ({p.stderr.strip()[-300:]})")
p = run(stopped, ranks, "--stop-after-steps", stop)
check(p.returncode == 143, f"stopped at step {stop}: exit 143 (got {p.returncode})")
partial = stopped + ".partial"
names = sorted(f for f in os.listdir(partial) if f.startswith("checkpoint"))
expected = ["checkpoint.h5"] + [f"checkpoint.rank{k}.h5" for k in range(1, int(ranks))]
check(names == sorted(expected), f"one checkpoint per rank: {names}")
other = int(ranks) + 1
p = run(stopped, other, "--restart", partial)
check(p.returncode == 2 and f"this checkpoint is of a run on {ranks} rank(s), this one has {other}" in p.stderr,
      f"a restart on {other} ranks refused, exit 2 (got {p.returncode}: {p.stderr.strip()[:300]})")
p = run(stopped, ranks, "--restart", partial)
check(p.returncode == 0, f"the restart on {ranks} ranks exits 0 ({p.stderr.strip()[-300:]})")
for name in ["events.csv", "energy.csv"]:
    a, b = read(os.path.join(whole, name)), read(os.path.join(stopped, name))
    check(a == b, f"{name} of the restarted run byte for byte the run left alone's ({len(b)} bytes)")
a, b = read(os.path.join(serial, "events.csv")), read(os.path.join(stopped, "events.csv"))
rows = a.count(b"\n") - 1
check(a == b, f"events.csv of the restarted run byte for byte the serial run's ({rows} events)")
check(not [f for f in os.listdir(stopped) if f.startswith("checkpoint")], "no checkpoint left in the finished folder")
with h5py.File(os.path.join(whole, "results.h5")) as fa, h5py.File(os.path.join(stopped, "results.h5")) as fb:
    names = []
    fa.visit(names.append)
    sets_ = [n for n in names if isinstance(fa[n], h5py.Dataset)]
    bad = [n for n in sets_ if n not in fb or not np.array_equal(fa[n][()], fb[n][()])]
    check(not bad, f"results.h5: {len(sets_)} datasets bit for bit the run left alone's ({bad[:3]})")

if not sigterm:
    sys.exit(1 if failures else 0)
# SIGTERM: on a longer run (so that the signal finds it stepping), against that run left alone.
sets += ["--set", f"time.end={long_end}"]
for d in ["whole_long", "signalled", "signalled.partial"]:
    shutil.rmtree(os.path.join(work, d), ignore_errors=True)
whole_long, signalled = os.path.join(work, "whole_long"), os.path.join(work, "signalled")
p = run(whole_long, ranks)
check(p.returncode == 0, f"the longer run on {ranks} ranks exits 0 ({p.stderr.strip()[-300:]})")
cmd = ["mpirun", "--oversubscribe", "-np", ranks, crackle, "run", scene, "--out", signalled, "--quiet", "--threads",
       "1"] + sets
job = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
# Once the ranks step (the first frame is written as the loop begins), however loaded the machine.
first_frame = os.path.join(signalled + ".partial", "results.h5")
end = time.monotonic() + 120
while not os.path.exists(first_frame) and time.monotonic() < end and job.poll() is None:
    time.sleep(0.1)
time.sleep(1.5)
job.send_signal(signal.SIGTERM)
_, err = job.communicate(timeout=120)
wait_for_folder(signalled + ".partial")
interrupted = [line for line in err.splitlines() if "interrupted (SIGTERM) at step" in line]
check(len(interrupted) == 1, f"SIGTERM: stopped, saying where ({interrupted or err.strip()[-600:]})")
names = sorted(f for f in os.listdir(signalled + ".partial") if f.startswith("checkpoint"))
check(names == sorted(expected), f"SIGTERM: one checkpoint per rank: {names}")
p = run(signalled, ranks, "--restart", signalled + ".partial")
check(p.returncode == 0, f"the restart after SIGTERM exits 0 ({p.stderr.strip()[-300:]})")
for name in ["events.csv", "energy.csv"]:
    a, b = read(os.path.join(whole_long, name)), read(os.path.join(signalled, name))
    check(a == b, f"after SIGTERM: {name} byte for byte the run left alone's ({len(b)} bytes)")
sys.exit(1 if failures else 0)
