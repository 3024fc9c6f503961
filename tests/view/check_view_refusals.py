"""ctest view_refuses_what_it_cannot_draw: `crackle view` on what a user may hand it by mistake.
A time that is not one (nan) is an input error at --time; a time beyond the last output draws the
last one and says so; a results.h5 cut short is named as such (exit 2, not a Python traceback);
an --out where nothing can be written is a write error (exit 1) naming the folder, without the
hint that a package is missing.

    python3 check_view_refusals.py CRACKLE SCENE WORK_DIR"""
import os
import shutil
import subprocess
import sys

from view_run import fresh_run

crackle, scene, work = sys.argv[1:4]
run = fresh_run(crackle, scene, work)
failures = []


def case(what, args, code, words, absent=()):
    p = subprocess.run([crackle, "view"] + args, capture_output=True, text=True)
    said = p.stdout + p.stderr
    ok = p.returncode == code and all(w in said for w in words) and not any(w in said for w in absent)
    print(("ok   " if ok else "FAIL ") + "%s: exit %d (want %d)\n%s" % (what, p.returncode, code, said))
    if not ok:
        failures.append(what)


case("--time nan", [run, "--time", "nan", "--out", os.path.join(work, "v1")], 2,
     ["--time: error:", "'nan' is not a time of the run"])
case("--time past the end", [run, "--time", "1000", "--out", os.path.join(work, "v2")], 0,
     ["--time 1000 s lies outside the run's outputs", "drawing the last one"])
cut = os.path.join(work, "cut")
shutil.copytree(run, cut)
size = os.path.getsize(os.path.join(cut, "results.h5"))
with open(os.path.join(cut, "results.h5"), "r+b") as f:
    f.truncate(size // 2)
case("results.h5 cut short", [cut, "--out", os.path.join(work, "v3")], 2,
     ["results.h5 cannot be read as a run's results (truncated"], ["Traceback"])
case("--out where nothing can be written", [run, "--out", "/proc/crackle-view"], 1,
     ["cannot write the pictures in /proc/crackle-view"], ["Traceback", "is missing"])
if failures:
    sys.exit("failed: " + ", ".join(failures))
