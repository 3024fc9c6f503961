"""Events as circles sized by energy, over a triangle field (sigma_1) of results.h5."""
from crackle_plot import start, save

data, png, plt = start("fracture_map.py INPUT.json OUTPUT.png")
import numpy as np

fig, ax = plt.subplots(figsize=(6, 5.5))
if "results_h5" in data:
    import h5py
    with h5py.File(data["results_h5"], "r") as h5:
        nodes = h5["mesh/nodes"][()]
        tri = h5["mesh/triangles"][()]
        steps = sorted(h5["steps"].keys(), key=int) if "steps" in h5 else []
        field = None
        if steps and data["field"] in h5["steps"][steps[-1]]:
            field = h5["steps"][steps[-1]][data["field"]][()].reshape(-1)
            if "displacement" in h5["steps"][steps[-1]]:
                u = h5["steps"][steps[-1]]["displacement"][()].reshape(len(nodes), -1)
                nodes = nodes.copy()
                nodes[:, : u.shape[1]] += u
    if field is not None and field.size == len(tri):
        pc = ax.tripcolor(nodes[:, 0], nodes[:, 1], tri, facecolors=field / 1e6, cmap="viridis")
        fig.colorbar(pc, ax=ax, label="%s (MPa)" % data["field"])
    else:  # no such triangle field in the last output: the mesh alone
        ax.triplot(nodes[:, 0], nodes[:, 1], tri, color="0.85", lw=0.2)
x, y, e = (np.asarray(data[k], float) for k in ("x", "y", "energy"))
if e.size:
    size = 10 + 290 * (np.log10(e) - np.log10(e).min()) / max(np.ptp(np.log10(e)), 1e-12)
    ax.scatter(x, y, s=size, facecolors="none", edgecolors="tab:red", lw=0.8, label="events (size ~ log energy)")
ax.set_aspect("equal")
ax.set_xlabel("x (m)")
ax.set_ylabel("y (m)")
ax.set_title(data.get("title") or "Fracture map, %d events" % e.size)
ax.legend(fontsize=8, loc="upper right")
save(fig, png)
