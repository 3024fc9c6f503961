#!/usr/bin/python3
"""crackle sweep on a scheduler: --emit slurm writes a job array whose tasks, run as Slurm would
(SLURM_ARRAY_TASK_ID set, the script run by bash), leave the variants that --collect gathers into
the same sweep.csv as the local sweep (all but the wall time); --emit list prints one command
per variant; a missing, running or failed variant is named, and exits 1.

usage: sweep_batch.py CRACKLE SWEEPS_DIR WORK_DIR"""
import csv
import os
import re
import shutil
import subprocess
import sys

crackle, sweeps, work = sys.argv[1:4]
failures = 0


def check(ok, what):
    global failures
    print(("ok: " if ok else "FAILED: ") + what)
    failures += not ok


def run(args, env=None):
    p = subprocess.run([crackle] + args, capture_output=True, text=True, env=env)
    return p.returncode, p.stdout, p.stderr


def rows(path):
    with open(path, newline="") as f:
        table = list(csv.reader(f))
    drop = table[0].index("wall_time_s")  # the only column a run's timing sets
    return [r[:drop] + r[drop + 1:] for r in table]


def run_tasks(folder, count):
    for k in range(count):
        env = dict(os.environ, SLURM_ARRAY_TASK_ID=str(k))
        p = subprocess.run(["bash", os.path.join(folder, "sweep.slurm")], env=env, capture_output=True, text=True)
        check(p.returncode == 0, f"task {k} of the job array exits 0 (got {p.returncode}: {p.stderr[-300:]})")


shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
two = os.path.join(sweeps, "two_sizes.yaml")
local, batch = os.path.join(work, "local"), os.path.join(work, "batch")

rc, out, err = run(["sweep", two, "--out", local, "--quiet", "--threads", "1"])
check(rc == 0, f"the local sweep exits 0 (got {rc}: {err[-300:]})")

# The job array: its #SBATCH lines, one task per variant.
rc, out, err = run(["sweep", two, "--emit", "slurm", "--out", batch, "--threads", "1"])
check(rc == 0, f"--emit slurm exits 0 (got {rc}: {err[-300:]})")
script = open(os.path.join(batch, "sweep.slurm")).read()
sbatch = dict(re.findall(r"^#SBATCH --([a-z-]+)=(.*)$", script, re.M))
check(script.startswith("#!/bin/bash\n"), "sweep.slurm is a bash script")
check(sbatch.get("array") == "0-1", f"#SBATCH --array=0-1 (got {sbatch.get('array')})")
check(sbatch.get("cpus-per-task") == "1", f"#SBATCH --cpus-per-task=1 (got {sbatch.get('cpus-per-task')})")
check(sbatch.get("output", "").startswith(os.path.abspath(batch) + "/logs/"), "the tasks' output goes to logs/")
commands = open(os.path.join(batch, "commands.txt")).read().splitlines()
check(len(commands) == 2, f"commands.txt holds one line per variant ({len(commands)})")
check(all(f"--out {os.path.abspath(batch)}/variant_{k} " in c for k, c in enumerate(commands)),
      "variant k runs into variant_k")
check("--set 'geometry.mesh.size=20 mm'" in commands[1], f"variant 1 sets its value, quoted: {commands[1]}")
check(not os.path.exists(os.path.join(batch, "sweep.csv")), "nothing is run at --emit")

run_tasks(batch, 2)
rc, out, err = run(["sweep", "--collect", batch])
check(rc == 0, f"--collect exits 0 when every variant finished (got {rc}: {err[-300:]})")
check(os.path.exists(os.path.join(batch, "sweep.png")), "--collect draws sweep.png")
check(rows(os.path.join(batch, "sweep.csv")) == rows(os.path.join(local, "sweep.csv")),
      "--collect's sweep.csv is the local sweep's, but for the wall time")

# --emit list: one command per variant on stdout, nothing else.
listed = os.path.join(work, "list")
rc, out, err = run(["sweep", two, "--emit", "list", "--out", listed, "--threads", "1"])
check(rc == 0 and out.splitlines() == open(os.path.join(listed, "commands.txt")).read().splitlines(),
      "--emit list prints commands.txt's lines")

# A variant missing, then one that fails: named, exit 1, the others kept.
shutil.rmtree(os.path.join(batch, "variant_1"))
os.remove(os.path.join(batch, "logs", "variant_1.log"))
rc, out, err = run(["sweep", "--collect", batch, "--quiet"])
table = rows(os.path.join(batch, "sweep.csv"))
status = table[0].index("status")
check(rc == 1 and "variant_1: missing" in err, f"a missing variant is named, exit 1 (got {rc}: {err.strip()})")
check(table[1][status] == "ok" and table[2][status].startswith("missing"), "its row says missing, the other's ok")

os.makedirs(os.path.join(batch, "variant_1.partial"))  # as a run writes it, before its end
rc, out, err = run(["sweep", "--collect", batch, "--quiet"])
check(rc == 1 and "variant_1: running" in err, f"a variant being written is running, exit 1 (got {rc}: {err.strip()})")

failing = os.path.join(work, "failing")
rc, out, err = run(["sweep", os.path.join(sweeps, "short_run.yaml"), "--emit", "list", "--out", failing])
for line in out.splitlines():
    subprocess.run(["bash", "-c", line])
rc, out, err = run(["sweep", "--collect", failing, "--quiet"])
table = rows(os.path.join(failing, "sweep.csv"))
status = table[0].index("status")
check(rc == 1 and table[1][status] == "ok", f"the finished variant of short_run is ok, exit 1 (got {rc})")
check(table[2][status].startswith("failed:") and "no velocity peak" in table[2][status],
      f"the failed one says why, from its log: {table[2][status]}")

# Bad use: exit 2, naming what is wrong.
rc, out, err = run(["sweep", two, "--emit", "pbs", "--out", os.path.join(work, "pbs")])
check(rc == 2 and "--emit slurm or --emit list" in err, f"--emit pbs is refused (exit {rc}: {err.strip()})")
rc, out, err = run(["sweep", "--collect", local])
check(rc == 2 and "sweep.json" in err, f"--collect of a folder --emit did not write is refused (exit {rc})")

print(f"{failures} failure(s)")
sys.exit(1 if failures else 0)
