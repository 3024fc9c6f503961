"""One hostile-input case: runs crackle with ARGS in a fresh folder WORK and checks its exit
status, the key words of its message, and (for runs) what summary.json reports.

usage: hostile.py CRACKLE WORK [--expect-exit N] [--expect REGEX]... [--absent REGEX]...
                  [--summary PATH=JSON]... [--nothing-written OUT] [--timeout S] -- ARGS...

ARGS are crackle's arguments; "{work}" in them is replaced by WORK (an output folder, a file
written there). --expect REGEX: stdout + stderr match it (each one given). --absent REGEX: they do
not. --summary fluid.volume_balance_error=null: WORK/out/summary.json holds that JSON value at that
dotted path. --nothing-written OUT: neither WORK/OUT nor WORK/OUT.partial exists afterwards (a
run refused before its first step writes nothing). --timeout: a case that hangs fails (default
60 s) instead of holding ctest."""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys

ap = argparse.ArgumentParser()
ap.add_argument("crackle")
ap.add_argument("work")
ap.add_argument("--expect-exit", type=int, default=0)
ap.add_argument("--expect", action="append", default=[])
ap.add_argument("--absent", action="append", default=[])
ap.add_argument("--summary", action="append", default=[])
ap.add_argument("--nothing-written", action="append", default=[])
ap.add_argument("--timeout", type=float, default=60.0)
if "--" not in sys.argv:
    sys.exit("usage: hostile.py CRACKLE WORK [options] -- ARGS...")
split = sys.argv.index("--")
a = ap.parse_args(sys.argv[1:split])
args = sys.argv[split + 1:]

shutil.rmtree(a.work, ignore_errors=True)
os.makedirs(a.work)
cmd = [a.crackle] + [x.replace("{work}", a.work) for x in args]
print("$ " + " ".join(cmd))
try:
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=a.timeout, errors="replace")
except subprocess.TimeoutExpired:
    print("FAIL: still running after %g s (the input should have been refused, or the run bounded)" % a.timeout)
    sys.exit(1)
text = run.stdout + run.stderr
print(text)
failures = []
if run.returncode != a.expect_exit:
    failures.append("exit status %d, expected %d" % (run.returncode, a.expect_exit))
for regex in a.expect:
    if not re.search(regex, text):
        failures.append("the output does not match '%s'" % regex)
for regex in a.absent:
    if re.search(regex, text):
        failures.append("the output matches '%s', which it should not" % regex)
for out in a.nothing_written:
    for path in (os.path.join(a.work, out), os.path.join(a.work, out + ".partial")):
        if os.path.exists(path):
            failures.append("%s exists: a run refused before its first step writes nothing" % path)
for item in a.summary:
    path, _, expected = item.partition("=")
    summary_file = os.path.join(a.work, "out", "summary.json")
    if not os.path.exists(summary_file):
        failures.append("no %s" % summary_file)
        continue
    value = json.load(open(summary_file))
    for key in path.split("."):
        value = value.get(key, "<missing>") if isinstance(value, dict) else "<missing>"
    if value != json.loads(expected):
        failures.append("summary.json %s = %r, expected %s" % (path, value, expected))
for f in failures:
    print("FAIL: " + f)
sys.exit(1 if failures else 0)
