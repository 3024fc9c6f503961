"""`crackle view`'s pictures of a run: PNG snapshots, a frame strip, an MP4 or GIF movie, and
view.json, which lists each picture with its output's time and where its axes lie in pixels.

    view.py RUN_DIR OUT_DIR --field F [--time T | --every | --movie FILE | --strip N]
            [--warp W] [--width PX --height PX] [--fps N]"""
import argparse
import json
import os
import shutil
import sys

from fracture_drawing import Results, draw, field_limits, read_events

parser = argparse.ArgumentParser(prog="view.py")
parser.add_argument("run")
parser.add_argument("out")
parser.add_argument("--field", default="sigma_1")
parser.add_argument("--time", type=float)
parser.add_argument("--every", action="store_true")
parser.add_argument("--movie")
parser.add_argument("--strip", type=int, default=0)
parser.add_argument("--warp", type=float, default=1.0)
parser.add_argument("--width", type=int, default=800)
parser.add_argument("--height", type=int, default=500)
parser.add_argument("--fps", type=int, default=8)
a = parser.parse_args()

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError as err:
    sys.stderr.write("error: crackle view needs matplotlib and numpy (%s)\n" % err)
    sys.exit(3)

results_file = os.path.join(a.run, "results.h5")
try:
    results = Results(results_file)
except (OSError, KeyError) as err:
    # h5py's OSError for a file cut short or not HDF5; KeyError for an HDF5 file without a mesh.
    sys.stderr.write("error: %s cannot be read as a run's results (truncated, or not crackle's): %s\n"
                     % (results_file, err))
    sys.exit(2)
if not results.steps:
    sys.stderr.write("error: %s has no outputs\n" % os.path.join(a.run, "results.h5"))
    sys.exit(2)
if field_limits(results, [len(results.steps) - 1], a.field) is None:
    known = sorted(set(results.h5["steps"][results.steps[-1]]) | set(results.h5["mesh"].get("fields", {})))
    sys.stderr.write("error: --field %s: no such field in results.h5; there are: %s\n" % (a.field, ", ".join(known)))
    sys.exit(2)
events = read_events(os.path.join(a.run, "events.csv"))
times = np.asarray(results.times)
last = len(results.steps) - 1
DPI = 100


def events_until(t):
    keep = events["time"] <= t
    return {k: v[keep] for k, v in events.items()}


def title(k):
    broken = results.array(k, "broken")
    n = int(np.sum(np.asarray(broken) > 0)) if broken is not None else 0
    return "t = %.4g ms, %d broken, %d events" % (1e3 * times[k], n, int(np.sum(events["time"] <= times[k])))


def frame(fig, k, limits, ax=None, colorbar=True):
    ax = ax or fig.add_subplot(1, 1, 1)
    drawn = draw(ax, results, k, a.field, limits, events_until(times[k]), events["energy"], a.warp,
                 colorbar=colorbar, title=title(k))
    return ax, len(drawn)


def pixels(fig, ax):
    """The axes' data box in image pixels (x0, y0 top-left, x1, y1), and its data limits."""
    fig.canvas.draw()
    box = ax.get_window_extent()
    height = fig.get_size_inches()[1] * DPI
    return {"axes_px": [box.x0, height - box.y1, box.x1, height - box.y0],
            "xlim": list(ax.get_xlim()), "ylim": list(ax.get_ylim())}


try:
    os.makedirs(a.out, exist_ok=True)
    probe = os.path.join(a.out, ".crackle-view-probe")
    open(probe, "w").close()
    os.remove(probe)
except OSError as err:
    sys.stderr.write("error: cannot write the pictures in %s: %s\n" % (a.out, err.strerror or err))
    sys.exit(1)
size = (2 * (a.width // 2) / DPI, 2 * (a.height // 2) / DPI)  # even: H.264 needs it
record = {"run": a.run, "field": a.field, "frames": []}
if a.movie:
    frames = list(range(len(results.steps)))
    limits = field_limits(results, frames, a.field)
    from matplotlib import animation
    fig = plt.figure(figsize=size, dpi=DPI)
    if a.movie.endswith(".gif"):
        writer = animation.PillowWriter(fps=a.fps)
    else:
        ffmpeg = shutil.which("ffmpeg")
        if ffmpeg is None:
            sys.stderr.write("error: --movie %s needs ffmpeg (apt-get install ffmpeg), or give a .gif\n" % a.movie)
            sys.exit(3)
        matplotlib.rcParams["animation.ffmpeg_path"] = ffmpeg
        writer = animation.FFMpegWriter(fps=a.fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p"])
    with writer.saving(fig, os.path.join(a.out, a.movie), DPI):
        for k in frames:
            fig.clf()
            ax, n = frame(fig, k, limits)
            fig.tight_layout()
            writer.grab_frame()
            record["frames"].append({"output": k, "time_s": times[k], "broken": n})
    record["movie"] = a.movie
elif a.strip > 0:
    count = min(a.strip, len(results.steps))
    frames = sorted(set(int(round(x)) for x in np.linspace(0, last, count + 1)[1:]))
    limits = field_limits(results, frames, a.field)
    fig, axes = plt.subplots(1, len(frames), figsize=size, dpi=DPI, squeeze=False)
    for i, k in enumerate(frames):
        ax, n = frame(fig, k, limits, axes[0][i], colorbar=(i == len(frames) - 1))
        ax.set_title("t = %.3g ms" % (1e3 * times[k]), fontsize=9)
        if ax.get_legend() is not None:  # one legend for the strip, below it
            ax.get_legend().remove()
        if i:
            ax.set_ylabel("")
        record["frames"].append({"output": k, "time_s": times[k], "broken": n})
    handles, labels = axes[0][-1].get_legend_handles_labels()
    if handles:
        fig.legend(handles, labels, loc="lower center", ncol=len(handles), fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.07 if handles else 0, 1, 1))
    png = "%s_strip.png" % a.field
    fig.savefig(os.path.join(a.out, png), dpi=DPI)
    record["strip"] = png
else:
    if a.every:
        frames = list(range(len(results.steps)))
    elif a.time is not None:
        frames = [int(np.argmin(np.abs(times - a.time)))]
        if a.time > times[-1] or a.time < times[0]:
            sys.stderr.write("note: --time %g s lies outside the run's outputs (%g to %g s): drawing the %s one\n"
                             % (a.time, times[0], times[-1], "last" if a.time > times[-1] else "first"))
    else:
        frames = [last]
    limits = field_limits(results, frames, a.field)
    for k in frames:
        fig = plt.figure(figsize=size, dpi=DPI)
        ax, n = frame(fig, k, limits)
        fig.tight_layout()
        png = "%s_%04d.png" % (a.field, k)
        fig.savefig(os.path.join(a.out, png), dpi=DPI)
        entry = {"file": png, "output": k, "time_s": times[k], "broken": n}
        entry.update(pixels(fig, ax))
        record["frames"].append(entry)
        plt.close(fig)
with open(os.path.join(a.out, "view.json"), "w") as f:
    json.dump(record, f, indent=1)
for entry in record["frames"]:
    if "file" in entry:
        print("wrote %s (t = %.6g s)" % (os.path.join(a.out, entry["file"]), entry["time_s"]))
for key in ("movie", "strip"):
    if key in record:
        print("wrote %s (%d frames)" % (os.path.join(a.out, record[key]), len(record["frames"])))
