"""ctest fracture_map_figure: the post-processor's map of a bar split on a bedding plane at
x = 20 mm (scenes/bar_split.yaml) draws the broken elements in the Mode I colour on the
bedding's column over the bar's height, the bedding's trace thin and grey before it breaks
(in `crackle view`, the same drawing), and the field's colour scale clipped to its 1st and
99th percentiles (summary.json's layout.field_range against results.h5).

    python3 check_fracture_map.py CRACKLE SCENE WORK_DIR"""
import json
import os
import subprocess
import sys

from view_run import Checks, fresh_run

import h5py
import matplotlib.image as mpimg
import numpy as np

crackle, scene, work = sys.argv[1:4]
run = fresh_run(crackle, scene, work)
check = Checks()


def draw_map(run_dir, name):
    pipeline = os.path.join(work, name + ".yaml")
    with open(pipeline, "w") as f:
        f.write("- {name: map, type: fracture_map_figure}\n")
    out = os.path.join(work, name)
    subprocess.run([crackle, "post", run_dir, "--pipeline", pipeline, "--out", out], check=True)
    with open(os.path.join(out, "summary.json")) as f:
        result = json.load(f)["post"]["map"]
    image = mpimg.imread(os.path.join(out, result["file"]))[:, :, :3]
    return result, image


def pixels(image, layout, colour, tolerance):
    """Pixels of `colour` (RGB in 0..1) inside the axes, as (columns, rows)."""
    x0, y0, x1, y1 = layout["axes_px"]
    rows, cols = np.nonzero(np.all(np.abs(image - np.asarray(colour)) < tolerance, axis=2))
    inside = (cols >= x0) & (cols <= x1) & (rows >= y0) & (rows <= y1)
    return cols[inside], rows[inside]


def bedding_column(layout):
    x0, _, x1, _ = layout["axes_px"]
    xmin, xmax = layout["xlim"]
    return x0 + (0.020 - xmin) / (xmax - xmin) * (x1 - x0)


result, image = draw_map(run, "map")
layout = result["layout"]
cols, rows = pixels(image, layout, (1.0, 0.0, 0.0), 0.2)
near = np.abs(cols - bedding_column(layout)) <= 4
check(cols.size > 50 and np.mean(near) > 0.95,
      "%d Mode I pixels, %.1f %% within 4 px of the bedding's column" % (cols.size, 100 * np.mean(near) if cols.size else 0))
_, y0, _, y1 = layout["axes_px"]
check(rows.size > 0 and (rows.max() - rows.min()) / (y1 - y0) > 0.8, "the broken bedding runs the bar's height")

# The colour scale: the 1st and 99th percentiles of sigma_1 at the last output, not its extremes.
with h5py.File(os.path.join(run, "results.h5"), "r") as h5:
    last = str(len(h5["steps"]) - 1)
    sigma = h5["steps"][last]["sigma_1"][()]
lo, hi = np.percentile(sigma, [1, 99])
got = layout["field_range"]
check(got is not None and abs(got[0] - lo) <= 1e-9 * abs(hi - lo) and abs(got[1] - hi) <= 1e-9 * abs(hi - lo),
      "colour range %s = sigma_1's 1st and 99th percentiles (%.6g, %.6g), inside its extremes (%.6g, %.6g)"
      % (got, lo, hi, sigma.min(), sigma.max()))

# Before the break (the run stopped at 20 us): the bedding's trace, thin and grey, no Mode I line.
early = os.path.join(work, "early")
subprocess.run([crackle, "run", scene, "--out", early, "--quiet", "--set", "time.end=20 us"], check=True)
with h5py.File(os.path.join(early, "results.h5"), "r") as h5:
    broken = int(np.sum(h5["steps"][str(len(h5["steps"]) - 1)]["broken"][()] > 0))
check(broken == 0, "at 20 us nothing has broken (%d)" % broken)
# A run without events has no post-processing: its map is `crackle view`'s, the same drawing.
shown = os.path.join(work, "view_early")
subprocess.run([crackle, "view", early, "--out", shown, "--width", "900", "--height", "400"], check=True)
with open(os.path.join(shown, "view.json")) as f:
    layout = json.load(f)["frames"][0]
image = mpimg.imread(os.path.join(shown, layout["file"]))[:, :, :3]
red, _ = pixels(image, layout, (1.0, 0.0, 0.0), 0.2)
grey, grey_rows = pixels(image, layout, (0x3c / 255, 0x3c / 255, 0x3c / 255), 0.03)
near = np.abs(grey - bedding_column(layout)) <= 4
check(red.size == 0, "before the break: %d Mode I pixels" % red.size)
check(grey.size > 20 and np.mean(near) > 0.9,
      "the bedding's trace: %d grey pixels, %.1f %% on its column" % (grey.size, 100 * np.mean(near) if grey.size else 0))
check.finish()
