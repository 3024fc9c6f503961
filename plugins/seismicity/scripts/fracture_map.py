"""Events as circles sized by energy, over a field (sigma_1) of the last output in results.h5,
with the bedding and DFN traces, the broken crack elements by mode and the wet network:
fracture_drawing.py, as `crackle view`. The field's colour scale is clipped to its 1st and 99th
percentiles, so that a few extreme triangles (a stiff casing's) do not flatten the rock's range.
With `layout` in the input, the axes' box in pixels, the data limits and the colour range go there."""
import json

from crackle_plot import start, save

data, png, plt = start("fracture_map.py INPUT.json OUTPUT.png")
import numpy as np
from fracture_drawing import EVENT_COLOUR, Results, draw, event_sizes, field_limits

events = {k: np.asarray(data[k], float) for k in ("x", "y", "energy")}
title = data.get("title") or "Fracture map, %d events" % events["x"].size
fig, ax = plt.subplots(figsize=(6, 5.5))
results = Results(data["results_h5"]) if "results_h5" in data else None
limits = None
if results is not None and results.steps:
    last = len(results.steps) - 1
    limits = field_limits(results, [last], data["field"])
    draw(ax, results, last, data["field"], limits=limits, events=events, title=title)
else:  # a catalogue without a run: the events alone
    if events["x"].size:
        ax.scatter(events["x"], events["y"], s=event_sizes(events["energy"], events["energy"]), facecolors="none",
                   edgecolors=EVENT_COLOUR, lw=0.8, label="events (size ~ log energy)")
        ax.legend(fontsize=8, loc="upper right")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title)
save(fig, png)
if "layout" in data:
    fig.canvas.draw()
    scale = 100.0 / fig.dpi  # save() writes at 100 dpi
    box = ax.get_window_extent()
    height = fig.get_size_inches()[1] * 100.0
    with open(data["layout"], "w") as f:
        json.dump({"axes_px": [scale * box.x0, height - scale * box.y1, scale * box.x1, height - scale * box.y0],
                   "xlim": list(ax.get_xlim()),
                   "ylim": list(ax.get_ylim()),
                   "field_range": None if limits is None else [float(limits[0]), float(limits[1])]}, f)
