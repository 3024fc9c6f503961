"""Draws one output of a run as the seed's figures do (Zhao et al. 2014, Figs. 4, 5, 7): a field on
the deformed mesh, the bedding planes and pre-existing fractures as thin grey traces, the broken
crack elements as lines coloured by failure mode, the wet network and the borehole when there is
fluid, and the events as circles sized by energy. Shared by
`crackle view` (view.py) and the fracture_map_figure post-processor (fracture_map.py)."""
import csv

import numpy as np

# Failure mode (0 none, 1 I, 2 II, 3 mixed) -> line colour: pure hues that no colour map below
# uses, so that a test can find the broken elements' pixels.
MODE_COLOURS = {1: ("#ff0000", "Mode I"), 2: ("#0000ff", "Mode II"), 3: ("#ff8c00", "mixed mode")}
# Interface kind (output field `interface`: 1 bedding, 2 pre-existing) -> its trace, thin and grey.
TRACE_STYLES = {1: ("#3c3c3c", "bedding"), 2: ("#8c8c8c", "pre-existing fracture")}
WET_COLOUR = "#00e5ff"
EVENT_COLOUR = "#ff00ff"
STRESS_LIKE = ("sigma_", "stress_", "fluid_pressure")


class Results:
    """results.h5 of a run: the mesh once, each output's datasets on demand."""

    def __init__(self, path):
        import h5py
        self.h5 = h5py.File(path, "r")
        mesh = self.h5["mesh"]
        self.nodes = mesh["nodes"][()][:, :2]
        self.triangles = mesh["triangles"][()]
        self.cracks = mesh["cracks"][()] if "cracks" in mesh else np.zeros((0, 2), int)
        self.steps = sorted(self.h5["steps"], key=int) if "steps" in self.h5 else []
        self.times = [float(self.h5["steps"][k].attrs["time"]) for k in self.steps]
        self.holes = np.zeros((0, 2), int)
        if "boundary" in mesh:
            names = mesh.attrs["boundary_names"]
            names = (names.decode() if isinstance(names, bytes) else str(names)).split(",")
            if "hole" in names:
                self.holes = mesh["boundary"][()][mesh["boundary_group"][()] == names.index("hole")]

    def array(self, k, name):
        """The array `name` of output k (a constant field from /mesh/fields), or None."""
        for group in (self.h5["steps"][self.steps[k]], self.h5["mesh"].get("fields", {})):
            if name in group:
                return group[name][()]
        return None

    def positions(self, k, warp=1.0):
        u = self.array(k, "displacement")
        return self.nodes if u is None else self.nodes + warp * u[:, :2]

    def on(self, values):
        """Where a field lives: 'triangle', 'crack' or 'node' (by its length; triangles first)."""
        n = len(values)
        return {len(self.nodes): "node", len(self.cracks): "crack", len(self.triangles): "triangle"}.get(n)


def read_events(path):
    """events.csv -> dict of arrays (time, x, y, energy); empty arrays without the file."""
    cols = {"time": [], "x": [], "y": [], "energy": []}
    try:
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                cols["time"].append(float(row["time_s"]))
                cols["x"].append(float(row["x_m"]))
                cols["y"].append(float(row["y_m"]))
                cols["energy"].append(float(row["energy_J"]))
    except FileNotFoundError:
        pass
    return {k: np.asarray(v, float) for k, v in cols.items()}


def field_scale(name):
    """(factor, unit label) for a colour bar: stresses and pressures in MPa."""
    return (1e-6, "MPa") if name.startswith(STRESS_LIKE) else (1.0, "")


def field_values(results, k, field):
    """A drawable scalar of output k: the field, a vector's magnitude, or None."""
    values = results.array(k, field)
    if values is None:
        return None
    values = np.asarray(values, float)
    return np.linalg.norm(values, axis=1) if values.ndim == 2 else values


def event_sizes(energy, all_energy):
    """Marker areas by log energy, on the scale of all the run's events (one scale per movie)."""
    if energy.size == 0:
        return energy
    logs = np.log10(np.maximum(all_energy, 1e-300))
    lo, span = logs.min(), max(np.ptp(logs), 1e-12)
    return 6 + 90 * (np.log10(np.maximum(energy, 1e-300)) - lo) / span  # small enough to show the fractures


def draw(ax, results, k, field="sigma_1", limits=None, events=None, all_energy=None, warp=1.0,
         colorbar=True, title=None):
    """Draws output k on `ax`; returns the broken elements' segments (deformed, in metres)."""
    from matplotlib.collections import LineCollection
    xy = results.positions(k, warp)
    tri = results.triangles
    values = field_values(results, k, field)
    where = results.on(values) if values is not None else None
    factor, unit = field_scale(field)
    artist = None
    if where == "triangle":
        artist = ax.tripcolor(xy[:, 0], xy[:, 1], tri, facecolors=values * factor, cmap="viridis",
                              vmin=None if limits is None else limits[0] * factor,
                              vmax=None if limits is None else limits[1] * factor)
    elif where == "node":
        artist = ax.tripcolor(xy[:, 0], xy[:, 1], tri, values * factor, cmap="viridis", shading="gouraud",
                              vmin=None if limits is None else limits[0] * factor,
                              vmax=None if limits is None else limits[1] * factor)
    else:  # no such field, or a crack field: the mesh in grey, the field on the crack lines below
        ax.tripcolor(xy[:, 0], xy[:, 1], tri, facecolors=np.zeros(len(tri)), cmap="Greys", vmin=0, vmax=4)
    segments = xy[results.cracks] if len(results.cracks) else np.zeros((0, 2, 2))
    if where == "crack":
        lines = LineCollection(segments, array=values * factor, cmap="viridis", linewidths=0.8)
        if limits is not None:
            lines.set_clim(limits[0] * factor, limits[1] * factor)
        artist = ax.add_collection(lines)
    if artist is not None and colorbar:
        label = field + (" (%s)" % unit if unit else "")
        ax.figure.colorbar(artist, ax=ax, label=label, fraction=0.046, pad=0.06)  # clear of the last x tick
    interface = results.array(k, "interface")
    if interface is not None and len(segments):  # the bedding planes and DFN traces, beneath the breaks
        kinds = np.asarray(interface)
        for kind, (colour, label) in TRACE_STYLES.items():
            if np.any(kinds == kind):
                # Not antialiased: a thin line keeps its own colour, not a blend with the field's.
                ax.add_collection(LineCollection(segments[kinds == kind], colors=colour, linewidths=0.6,
                                                 antialiaseds=False, label=label))
    wet = results.array(k, "wet")
    fluid = wet is not None
    if fluid and np.any(wet > 0.5):
        ax.add_collection(LineCollection(segments[wet > 0.5], colors=WET_COLOUR, linewidths=3.0, label="wet"))
    if len(results.holes):
        ax.add_collection(LineCollection(xy[results.holes], colors=WET_COLOUR if fluid else "k",
                                         linewidths=2.0 if fluid else 0.8))
    broken = results.array(k, "broken")
    mode = results.array(k, "mode")
    drawn = np.zeros((0, 2, 2))
    if broken is not None and len(segments):
        is_broken = np.asarray(broken) > 0
        drawn = segments[is_broken]
        if mode is None:  # the run did not write `mode`: broken, of unknown mode
            ax.add_collection(LineCollection(drawn, colors="k", linewidths=1.6, label="broken"))
        else:
            modes = np.asarray(mode)[is_broken]
            for m, (colour, label) in MODE_COLOURS.items():
                if np.any(modes == m):
                    ax.add_collection(LineCollection(drawn[modes == m], colors=colour, linewidths=1.6, label=label))
    if events is not None and events["x"].size:
        ax.scatter(events["x"], events["y"], s=event_sizes(events["energy"], all_energy if all_energy is not None
                                                            else events["energy"]),
                   facecolors="none", edgecolors=EVENT_COLOUR, linewidths=0.8, label="events (size ~ log energy)")
    ax.set_xlim(results.nodes[:, 0].min(), results.nodes[:, 0].max())
    ax.set_ylim(results.nodes[:, 1].min(), results.nodes[:, 1].max())
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    handles, _ = ax.get_legend_handles_labels()
    rows = -(-len(handles) // 4)
    if handles:  # rows of four above the axes, under the title: it hides nothing of the picture
        ax.legend(fontsize=7, loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=4, frameon=False)
    if title is not None:
        ax.set_title(title, pad=6 + 13 * rows)
    return drawn


def field_limits(results, frames, field):
    """One colour scale for all `frames`: the 1st and 99th percentiles of the field over them."""
    parts = [v for v in (field_values(results, k, field) for k in frames) if v is not None]
    if not parts:
        return None
    values = np.concatenate(parts)
    lo, hi = np.percentile(values, [1, 99])
    return (lo, hi) if hi > lo else (lo - 1.0, lo + 1.0)
