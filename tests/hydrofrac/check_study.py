"""ctest hydrofrac_study_smallest_variant_fills_every_column: the resolution study's chain end
to end on its smallest variant (sweeps/example1_study_smallest.yaml): crackle sweep, then
scripts/hydrofrac_study.py, whose table must have every column filled (a b-value, a D-value,
speeds, the breakdown, the cost; a further b-value may instead say that the events are too few
for it), and its figure drawn.

    python3 check_study.py CRACKLE SWEEP STUDY_SCRIPT WORK_DIR"""
import csv
import os
import shutil
import subprocess
import sys

crackle, sweep, study, work = sys.argv[1:5]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
out = os.path.join(work, "sweep")
subprocess.run([crackle, "sweep", sweep, "--out", out, "--quiet"], check=True)
table, figure = os.path.join(work, "study.csv"), os.path.join(work, "study.png")
subprocess.run(["/usr/bin/python3", study, out, "--csv", table, "--figure", figure], check=True,
               stdout=subprocess.DEVNULL)
with open(table, newline="") as f:
    rows = list(csv.DictReader(f))
failures = []
if len(rows) != 1:
    failures.append("%d rows, 1 expected" % len(rows))
needed = ("b: b_raw (raw, energy)", "b: b_moment (raw, moment)", "D: D_raw", "speeds_m_s", "breakdown_MPa",
          "wall_s", "triangle_steps")
for column, value in (rows[0].items() if rows else []):
    # A statistic the variant's events cannot give (too few above Mc, too few differences for
    # b-positive) says so in its cell; the columns the study cannot do without must hold values.
    says_why = "error" in value and ("fewer than" in value or "need at least" in value)
    filled = value != "" and "nan" not in value.lower() and ("error" not in value or
                                                            (says_why and column not in needed))
    print(("ok   " if filled else "FAIL ") + "%s: %s" % (column, value))
    if not filled:
        failures.append(column)
for column in needed + ("b: b_plus (raw, energy)", "b: b_eq (clustered, energy)"):
    if rows and column not in rows[0]:
        failures.append("no column " + column)
        print("FAIL no column " + column)
if not os.path.getsize(figure) > 10000:
    failures.append("no figure")
print("%d failures" % len(failures))
sys.exit(1 if failures else 0)
