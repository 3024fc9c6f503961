"""ctest view_snapshot: `crackle view` of a bar split on a bedding plane at x = 20 mm
(scenes/bar_split.yaml): the picture has the size asked for, the broken elements' pixels (pure
red, Mode I) lie on the bedding's column and run its height, an output before the break has
none, the movie has one frame per output and a strip of three outputs ends at the last.

    python3 check_view.py CRACKLE SCENE WORK_DIR"""
import json
import os
import subprocess
import sys

from view_run import fresh_run

import h5py
import matplotlib.image as mpimg
import numpy as np

crackle, scene, work = sys.argv[1:4]
run = fresh_run(crackle, scene, work)
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def view(*args):
    out = os.path.join(work, "view_%d" % len(os.listdir(work)))
    subprocess.run([crackle, "view", run, "--out", out, "--width", "900", "--height", "400"] + list(args), check=True)
    with open(os.path.join(out, "view.json")) as f:
        return out, json.load(f)


def red_pixels(out, entry):
    """Pixels of the Mode I colour inside the axes, as (column, row) in data-box fractions."""
    image = mpimg.imread(os.path.join(out, entry["file"]))[:, :, :3]
    x0, y0, x1, y1 = entry["axes_px"]
    rows, cols = np.nonzero((image[:, :, 0] > 0.8) & (image[:, :, 1] < 0.25) & (image[:, :, 2] < 0.25))
    inside = (cols >= x0) & (cols <= x1) & (rows >= y0) & (rows <= y1)
    return image.shape, cols[inside], rows[inside], (x0, y0, x1, y1)


with h5py.File(os.path.join(run, "results.h5"), "r") as h5:
    outputs = len(h5["steps"])
    broken = int(np.sum(h5["steps"][str(outputs - 1)]["broken"][()] > 0))
check(broken >= 4, "the bar broke: %d elements" % broken)

# The last output: the crack's pixels on the bedding.
out, record = view()
entry = record["frames"][0]
shape, cols, rows, (x0, y0, x1, y1) = red_pixels(out, entry)
check(shape[:2] == (400, 900), "picture size %dx%d (900x400 asked)" % (shape[1], shape[0]))
xmin, xmax = entry["xlim"]
column = x0 + (0.020 - xmin) / (xmax - xmin) * (x1 - x0)
near = np.abs(cols - column) <= 4
check(cols.size > 50 and np.mean(near) > 0.95,
      "%d red pixels, %.1f %% within 4 px of x = 20 mm (column %.1f)" % (cols.size, 100 * np.mean(near) if cols.size else 0, column))
span = (rows.max() - rows.min()) / (y1 - y0) if rows.size else 0.0
check(span > 0.8, "the red line runs %.0f %% of the bar's height" % (100 * span))

# Before the break (t = 0): no broken element drawn.
out, record = view("--time", "0")
shape, cols, rows, _ = red_pixels(out, record["frames"][0])
check(record["frames"][0]["output"] == 0 and cols.size == 0, "t = 0: %d red pixels" % cols.size)

# The movie: one frame per output, at the size asked for.
out, record = view("--movie")
probe = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-show_entries", "stream=width,height,nb_read_frames",
                        "-of", "csv=p=0", os.path.join(out, "sigma_1.mp4")], capture_output=True, text=True)
check(probe.stdout.strip() == "900,400,%d" % outputs, "movie width,height,frames: %s (900,400,%d expected)"
      % (probe.stdout.strip(), outputs))
# A strip of three outputs: one picture, the last output among them.
out, record = view("--strip", "3")
strip = mpimg.imread(os.path.join(out, record["strip"]))
frames = [f["output"] for f in record["frames"]]
check(strip.shape[:2] == (400, 900) and len(frames) == 3 and frames[-1] == outputs - 1,
      "strip %dx%d of outputs %s" % (strip.shape[1], strip.shape[0], frames))
print("%d failures" % len(failures))
sys.exit(1 if failures else 0)
