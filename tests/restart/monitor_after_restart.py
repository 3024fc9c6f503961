#!/usr/bin/python3
"""A run stopped before its end with a verification monitor (--stop-after-steps) exits 143 like
any stopped run, its monitor's verdict waiting (no verification block yet), and the restart's end
gives the verification block of the run left alone exactly.

usage: monitor_after_restart.py CRACKLE SCENE WORK_DIR STOP_STEP"""
import json
import os
import shutil
import subprocess
import sys

crackle, scene, work, stop = sys.argv[1:5]
failures = 0


def check(ok, what):
    global failures
    print(("ok: " if ok else "FAILED: ") + what)
    failures += not ok


def run(out, *extra):
    cmd = [crackle, "run", scene, "--out", out, "--quiet", "--threads", "1"] + list(extra)
    return subprocess.run(cmd, capture_output=True, text=True)


for d in ["alone", "stopped", "stopped.partial"]:
    shutil.rmtree(os.path.join(work, d), ignore_errors=True)
alone, stopped = os.path.join(work, "alone"), os.path.join(work, "stopped")
p = run(alone)
check(p.returncode == 0, f"the run left alone exits 0 ({p.stderr.strip()[-300:]})")
with open(os.path.join(alone, "summary.json")) as f:
    expected = json.load(f).get("verification")
check(expected is not None, f"the run left alone has its verification block ({expected})")
p = run(stopped, "--stop-after-steps", stop)
check(p.returncode == 143, f"stopped at step {stop}: exit 143, not the monitor's failure (got {p.returncode}: "
      f"{p.stderr.strip()[-300:]})")
with open(os.path.join(stopped + ".partial", "summary.json")) as f:
    partial = json.load(f)
check("verification" not in partial and "interrupted" in partial,
      f"the stopped run's summary: interrupted, no verdict yet ({partial.get('verification')})")
p = run(stopped, "--restart", stopped + ".partial")
check(p.returncode == 0, f"the restart exits 0 ({p.stderr.strip()[-300:]})")
with open(os.path.join(stopped, "summary.json")) as f:
    got = json.load(f).get("verification")
check(got == expected, f"the restart's verification block is the run left alone's ({got})")
sys.exit(1 if failures else 0)
