"""Writes docs/accuracy.md from the sweep tables that scripts/accuracy.sh copied into
docs/figures/ (accuracy_p_wave_*.csv, accuracy_brazilian_*.csv), with the convergence figures
accuracy_p_wave_convergence.png and accuracy_brazilian_convergence.png.
usage: accuracy_report.py FIGURES_DIR OUTPUT.md"""
import csv
import os
import platform
import sys

import numpy as np

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

TARGET = 0.02  # the 2 % the recommendation is for

figures, md_path = sys.argv[1], sys.argv[2]


def read(name):
    with open(os.path.join(figures, name), newline="") as f:
        return [r for r in csv.DictReader(f) if r["status"] == "ok"]


def metres(text):
    value, unit = text.split()
    return float(value) * {"mm": 1e-3, "cm": 1e-2, "m": 1.0}[unit]


def per_ms(r):
    return float(r["wall_time_s"]) / (1e3 * float(r["simulated_time_s"]))


def save_figure(fig, ax, ylabel, title, name):
    """The common ending of every convergence figure: labels, grid, legend, file."""
    ax.set_xlabel("element size h (mm)")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(figures, name), dpi=90)


h_rows = read("accuracy_p_wave_h.csv")
s_rows = read("accuracy_p_wave_safety.csv")
seed_rows = read("accuracy_p_wave_seed.csv")
width_rows = read("accuracy_p_wave_width.csv")
h = np.array([metres(r["geometry.mesh.size"]) for r in h_rows])
err = np.array([float(r["error"]) for r in h_rows])
# Least squares of log|e| = log C + p log h.
p, log_c = np.polyfit(np.log(h), np.log(np.abs(err)), 1)
h_fit = float(np.exp((np.log(TARGET) - log_c) / p))
# Worst |error| at this size or any finer one: the error of an unstructured mesh at one size
# depends on how its rows of triangles fall, so a recommendation needs the envelope.
worst = np.array([np.abs(err[h <= hi]).max() for hi in h])
p_env, log_c_env = np.polyfit(np.log(h), np.log(worst), 1)


def largest_within(target):
    ok = [i for i in range(len(h)) if worst[i] <= target]
    return max(ok, key=lambda i: h[i]) if ok else None


pick = largest_within(TARGET)
pick_1 = largest_within(0.01)

fig, ax = plt.subplots(figsize=(6, 4.5))
ax.loglog(h * 1e3, 100 * np.abs(err), "o", color="tab:blue", label="measured |error|")
hh = np.geomspace(h.min(), h.max(), 50)
ax.loglog(hh * 1e3, 100 * np.exp(log_c) * hh ** p, "-", color="tab:red",
          label="fit of all: |error| ~ h^%.2f" % p)
ax.loglog(h * 1e3, 100 * worst, "s--", mfc="none", color="tab:orange",
          label="worst at this h or finer (fit h^%.2f)" % p_env)
ax.axhline(100 * TARGET, color="0.5", ls="--", lw=1, label="2 %")
save_figure(fig, ax, "|error| of the P-wave speed (%)", "P-wave speed: convergence in the element size", "accuracy_p_wave_convergence.png")


def table(rows, keys, extra=None):
    head = " | ".join(k.split(".")[-1] for k in keys)
    more = " | %s" % extra[0] if extra else ""
    lines = ["| %s | triangles | steps | dt (us) | measured (m/s) | error (%%)%s | wall time (s) | s per ms simulated |"
             % (head, more),
             "| " + " | ".join("---" for _ in keys) + " | ---: | ---: | ---: | ---: | ---: |" + (" ---: |" if extra else "")
             + " ---: | ---: |"]
    for i, r in enumerate(rows):
        cells = " | ".join(r[k] for k in keys)
        more = " | %.2f" % extra[1][i] if extra else ""
        lines.append("| %s | %s | %s | %.3f | %.1f | %+.2f%s | %.3f | %.3f |" % (
            cells, r["triangles"], r["steps"], 1e6 * float(r["dt_s"]), float(r["measured"]),
            100 * float(r["error"]), more, float(r["wall_time_s"]), per_ms(r)))
    return "\n".join(lines)


expected = float(h_rows[0]["expected"])


def cost_text(i):
    r = h_rows[i]
    ns = 1e9 * float(r["wall_time_s"]) / (float(r["triangles"]) * float(r["steps"]))
    return ("h <= %s (%.0f elements per pulse length of 0.32 m), costing %.3f s per millisecond simulated "
            "(%s triangles, %.3f s for the 0.5 ms run, %.0f ns per triangle-step)"
            % (r["geometry.mesh.size"], 0.32 / h[i], per_ms(r), r["triangles"], float(r["wall_time_s"]), ns))


if pick is not None:
    recommendation = "**For 2 %% on the wave speed: %s** on this machine, one thread, safety 0.5." % cost_text(pick)
    if pick_1 is not None:
        recommendation += " For 1 %%: %s." % cost_text(pick_1)
else:
    recommendation = "No element size of the sweep keeps the error within 2 % at every finer size."
recommendation += (" These are the largest sizes whose error and that of every finer size of the sweep "
                   "stay within the bound (the envelope above), not the fit, which is too loose for a mesh "
                   "that may fall on an unlucky size.")

sizes = sorted({r["geometry.mesh.size"] for r in s_rows}, key=metres)
safety_lines = []
for size in sizes:
    rows = sorted((r for r in s_rows if r["geometry.mesh.size"] == size), key=lambda r: float(r["time.safety"]))
    below = [r for r in rows if float(r["time.safety"]) < 0.95]
    spread = max(float(r["error"]) for r in below) - min(float(r["error"]) for r in below)
    safety_lines.append(
        "- h = %s: from safety %s to %s the error moves by %.2f percentage points while the wall time "
        "falls from %.2f s to %.2f s; at safety %s it is %+.2f %%."
        % (size, below[0]["time.safety"], below[-1]["time.safety"], 100 * spread, float(below[0]["wall_time_s"]),
           float(below[-1]["wall_time_s"]), rows[-1]["time.safety"], 100 * float(rows[-1]["error"])))
safety_text = "\n".join(safety_lines)

seed_spread = {}
for r in seed_rows:
    seed_spread.setdefault(r["geometry.mesh.size"], []).append(100 * float(r["error"]))
seed_text = ", ".join("%s: %+.2f to %+.2f %%" % (size, min(e), max(e))
                      for size, e in sorted(seed_spread.items(), key=lambda kv: metres(kv[0])))
seed_width = max(max(e) - min(e) for e in seed_spread.values())
by_size = {}
for r in width_rows:
    by_size.setdefault(r["geometry.mesh.size"], []).append(r)
width_text = "; ".join(
    "%s: %+.2f %% (0.08 m) and %+.2f %% (0.32 m)" % (size, 100 * float(rs[0]["error"]), 100 * float(rs[1]["error"]))
    for size, rs in by_size.items())
coarse = [i for i in range(len(h)) if h[i] >= 0.01 - 1e-12]
swing = ", ".join("%+.2f %%" % (100 * err[i]) for i in coarse) + " from %s down to %s" % (
    h_rows[coarse[0]]["geometry.mesh.size"], h_rows[coarse[-1]]["geometry.mesh.size"])

# The Brazilian disc: indirect tensile strength against f_t.
b_rows = read("accuracy_brazilian_h.csv")
bs_rows = read("accuracy_brazilian_safety.csv")
bh = np.array([metres(r["geometry.mesh.size"]) for r in b_rows])
berr = np.array([float(r["error"]) for r in b_rows])
finest = int(np.argmin(bh))
# Against the finest mesh: what refining further would still change (the discretisation part).
bdiff = np.abs(berr - berr[finest])
coarser = [i for i in range(len(bh)) if i != finest]
bp, blog_c = np.polyfit(np.log(bh[coarser]), np.log(np.maximum(bdiff[coarser], 1e-6)), 1)
# The scene's material: E = 30 GPa, G_I = 10 J/m^2, f_t = 5 MPa; D = 50 mm.
l_ch = 30e9 * 10.0 / 5e6 ** 2

fig, ax = plt.subplots(figsize=(6, 4.5))
ax.semilogx(bh * 1e3, 100 * berr, "o-", color="tab:blue", label="2P/(pi D t) / f_t - 1")
ax.semilogx(bh[coarser] * 1e3, 100 * bdiff[coarser], "s--", mfc="none", color="tab:orange",
            label="|difference from the finest mesh|")
ax.axhline(15, color="0.5", ls="--", lw=1, label="15 % (issue 3's bound)")
save_figure(fig, ax, "%", "Brazilian strength against the element size", "accuracy_brazilian_convergence.png")


def closed_form_table(rows, keys, measured_head, measured_text, error_digits=2):
    """Rows of a sweep on a closed-form scene: sizes, cost, the measured value and its error."""
    head = " | ".join(k.split(".")[-1] for k in keys)
    lines = ["| %s | triangles | crack elements | steps | dt (ns) | %s | error (%%) | wall time (s) | s per ms simulated |"
             % (head, measured_head),
             "| " + " | ".join("---" for _ in keys) + " | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for r in rows:
        lines.append("| %s | %s | %s | %s | %.2f | %s | %+.*f | %.2f | %.2f |" % (
            " | ".join(r[k] for k in keys), r["triangles"], r["crack_elements"], r["steps"], 1e9 * float(r["dt_s"]),
            measured_text(float(r["measured"])), error_digits, 100 * float(r["error"]), float(r["wall_time_s"]),
            per_ms(r)))
    return "\n".join(lines)


def brazilian_table(rows, keys):
    return closed_form_table(rows, keys, "2P/(pi D t) (MPa)", lambda v: "%.3f" % (v / 1e6))


b_lines = []
for target in (0.02, 0.01):
    ok = [i for i in coarser if all(bdiff[j] <= target for j in coarser if bh[j] <= bh[i])]
    if not ok:
        b_lines.append("no coarser size of the sweep stays within %.0f percentage points of the finest" % (100 * target))
        continue
    r = b_rows[max(ok, key=lambda i: bh[i])]
    i = max(ok, key=lambda i: bh[i])
    b_lines.append("within %.0f percentage points of the finest mesh, h <= %s (D/h = %.0f; %s triangles, %.2f s for "
                   "the %.1f ms run, %.2f s per millisecond simulated)" % (
                       100 * target, r["geometry.mesh.size"], 0.05 / bh[i], r["triangles"], float(r["wall_time_s"]),
                       1e3 * float(r["simulated_time_s"]), per_ms(r)))
b_recommendation = "; ".join(b_lines)
b_trend = "grows" if berr[finest] > berr[int(np.argmax(bh))] else "falls"
bs_sorted = sorted(bs_rows, key=lambda r: float(r["time.safety"]))
bs_spread = max(float(r["error"]) for r in bs_sorted) - min(float(r["error"]) for r in bs_sorted)

# The fracture energy of a bedding plane against G_I.
f_rows = read("accuracy_fracture_energy_h.csv")
fs_rows = sorted(read("accuracy_fracture_energy_safety.csv"), key=lambda r: float(r["time.safety"]))
fh = np.array([metres(r["geometry.mesh.size"]) for r in f_rows])
ferr = np.array([float(r["error"]) for r in f_rows])


def power_law_figure(h, err, ylabel, title, name):
    """|error| against h on log axes with its least-squares power law; returns (order, log C)."""
    p, log_c = np.polyfit(np.log(h), np.log(np.abs(err)), 1)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.loglog(h * 1e3, 100 * np.abs(err), "o", color="tab:blue", label="measured |error|")
    hh = np.geomspace(h.min(), h.max(), 50)
    ax.loglog(hh * 1e3, 100 * np.exp(log_c) * hh ** p, "-", color="tab:red", label="fit: |error| ~ h^%.2f" % p)
    save_figure(fig, ax, ylabel, title, name)
    return p, log_c


fp, flog_c = power_law_figure(fh, ferr, "|dissipated energy / G_I - 1| (%)",
                              "Fracture energy of a bedding plane: convergence in h", "accuracy_fracture_energy_convergence.png")


def energy_table(rows, keys):
    return closed_form_table(rows, keys, "energy (J/m^2)", lambda v: "%.4f" % v, 3)


f_ok = [i for i in range(len(fh)) if abs(ferr[i]) <= 0.01]
f_pick = f_rows[max(f_ok, key=lambda i: fh[i])] if f_ok else None
f_recommendation = ("for 1 %% on the fracture energy, h <= %s (%s triangles, %.2f s per millisecond simulated)"
                    % (f_pick["geometry.mesh.size"], f_pick["triangles"], per_ms(f_pick)) if f_pick else
                    "no size of the sweep reaches 1 %")
fs_spread = max(float(r["error"]) for r in fs_rows) - min(float(r["error"]) for r in fs_rows)

# Sneddon's pressurised crack: the fluid driver under pressure control.
sn_rows = read("accuracy_sneddon_h.csv") if os.path.exists(os.path.join(figures, "accuracy_sneddon_h.csv")) else []
sneddon_text = ""
if sn_rows:
    sh = np.array([metres(r["geometry.polylines.0.size"]) for r in sn_rows])
    serr = np.array([float(r["error"]) for r in sn_rows])
    sp, slog_c = power_law_figure(sh, serr, "|crack volume / Sneddon - 1| (%)",
                                  "Sneddon crack: convergence in h along the crack", "accuracy_sneddon_convergence.png")
    s_ok = [i for i in range(len(sh)) if abs(serr[i]) <= 0.02]
    s_pick = sn_rows[max(s_ok, key=lambda i: sh[i])] if s_ok else None
    s_recommendation = ("for 2 %% on the volume, crack elements of %s or less (a/%.0f; %s triangles, %.2f s per "
                        "millisecond simulated)" % (s_pick["geometry.polylines.0.size"], 0.1 / metres(s_pick["geometry.polylines.0.size"]),
                                                    s_pick["triangles"], per_ms(s_pick)) if s_pick else "no size of the sweep reaches 2 %")
    table_text = closed_form_table(sn_rows, ["geometry.polylines.0.size"], "volume (mm^2)", lambda v: "%.3f" % (v * 1e6))
    sneddon_text = f"""
## Sneddon's pressurised crack (fluid driver, pressure control)
`configs/verification/sneddon.yaml`: a pre-existing straight crack of half-length a = 0.1 m in a
plate 40 a wide (E = 30 GPa, nu = 0.25), crack elements on the crack only (`cracks.bulk: false`),
pressurised by the `injection` driver to 10 MPa over a 1 ms ramp and held; the `sneddon_probe`
monitor averages the area between the faces from 2 ms to 2.5 ms and compares it with
2 pi (1 - nu^2) p a^2 / E. The far mesh is 0.1 m, graded over 1 m: with 0.25 m over 0.6 m the
volume stalled near -4 % whatever the size along the crack (the stiffness of the coarse far field).

{table_text}

Least squares of log|error| against log h: **order {sp:.2f}** (|error| = {np.exp(slog_c):.3g} h^{sp:.2f}).
Recommended: {s_recommendation}. The time step follows the smallest triangle at the crack, so the
cost grows like h^-1 in steps on top of the triangles near the crack. The opening at the centre
converges faster (-1.94, -1.00, -0.52 % at 5, 2.5 and 1.25 mm; `tests/fluid`): the missing volume
is at the tips, where the linear elements cannot follow sqrt(a^2 - x^2).

![Sneddon convergence](figures/accuracy_sneddon_convergence.png)
![Sneddon error against wall time](figures/accuracy_sneddon_h.png)
"""

# KGD, toughness dominated: the fluid driver under rate control, fracturing a weak interface.
kgd_rows = read("accuracy_kgd_h.csv") if os.path.exists(os.path.join(figures, "accuracy_kgd_h.csv")) else []
kgd_text = ""
if kgd_rows:
    kh = np.array([metres(r["geometry.polylines.1.size"]) for r in kgd_rows])
    kerr = np.array([float(r["error"]) for r in kgd_rows])
    kfin = int(np.argmin(kh))
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.semilogx(kh * 1e3, 100 * kerr, "o-", color="tab:blue", label="l_wet / l_KGD - 1")
    ax.axhline(10, color="0.5", ls="--", lw=1, label="10 % (the test's bound)")
    ax.axhline(-10, color="0.5", ls="--", lw=1)
    save_figure(fig, ax, "half-length error (%)", "KGD (toughness dominated): half-length against h", "accuracy_kgd_convergence.png")
    k_ok = [i for i in range(len(kh)) if all(abs(kerr[j]) <= 0.05 for j in range(len(kh)) if kh[j] <= kh[i])]
    k_pick = kgd_rows[max(k_ok, key=lambda i: kh[i])] if k_ok else None
    k_recommendation = ("within 5 %% at this size and every finer one: elements of %s or less along the path "
                        "(%s triangles, %.2f s per millisecond simulated)" % (
                            k_pick["geometry.polylines.1.size"], k_pick["triangles"], per_ms(k_pick)) if k_pick else
                        "no size of the sweep stays within 5 %")
    k_table = closed_form_table(kgd_rows, ["geometry.polylines.1.size"], "half-length (mm)", lambda v: "%.2f" % (v * 1e3))
    kgd_text = f"""
## KGD, toughness dominated (fluid driver, rate control)
`configs/verification/kgd_toughness.yaml`: water pumped at Q = 2.2e-3 m^2/s into a notch of
20 mm at the centre of a weak straight interface (Mode I cohesive law, f_t = 14 MPa,
G_I = 50 J/m^2) in a 2 m plate with absorbing edges, `cracks.bulk: false`, `wet: opened` (no fluid
lag; see [fluid.md](fluid.md)); the `kgd_probe` monitor takes half the extent of the wet elements
at t = 2 ms against 0.932388 (E' Q t / K')^(2/3), K' = 4 sqrt(2/pi) sqrt(E' G_I) (99.5 mm). The
notch and the interface share the element size of the first column.

{k_table}

The error does not fall to zero: from 4 mm down it settles at +{100 * kerr[kfin]:.1f} % (the finest size), the
fluid front running ahead of the LEFM tip by part of the cohesive zone (E' G_I / f_t^2 = 8 mm here;
the broken, traction-free extent is 0.91 of KGD's at 2 mm, `tests/hydrofrac`). Coarser than 4 mm
the zone is not resolved and the fracture lags: {100 * kerr[int(np.argmax(kh))]:+.1f} % at {kgd_rows[int(np.argmax(kh))]["geometry.polylines.1.size"]}. Recommended:
{k_recommendation}.

![KGD convergence](figures/accuracy_kgd_convergence.png)
![KGD error against wall time](figures/accuracy_kgd_h.png)
"""

text = f"""# What accuracy costs in time

The accuracy-against-cost study of issue 5, on the closed-form scenes that report their own
error through a `monitor` (`summary.json` `verification`). This page is generated by
`scripts/accuracy.sh` from `crackle sweep` runs; every number is in
`docs/figures/accuracy_*.csv`.

## The scene: P-wave speed in a strip
`configs/verification/p_wave.yaml`: a strip of 1.6 m x 0.08 m (E = 30 GPa, nu = 0.25,
rho = 2700 kg/m^3, no damping), rollers on top and bottom (exact for a plane wave), a half-sine
velocity pulse of 88 us (0.32 m long) driven into the left end. The `wave_speed_probe` monitor
(plugins/verification) takes the time of the peak of the mean x velocity on two lines of nodes,
x = 0.4 m and x = 1.2 m (embedded polylines, so the mesh has nodes on them at every size), with
a parabola through the three samples around the peak (velocities live at half steps), and
compares 0.8 m over the time difference with c_p = sqrt((lambda + 2 mu)/rho) = {expected:.2f} m/s
of the material's bulk law. The mesh is unstructured (Gmsh Frontal-Delaunay, seed 1); the pulse
length is fixed, so a smaller h means more elements per wavelength. The run stops at 0.5 ms,
before the reflection from the free end reaches the second probe.

## Error against element size (safety 0.5)
{table(h_rows, ["geometry.mesh.size"], ("worst at <= h (%)", 100 * worst))}

The error is not a smooth function of h: it changes sign from one size to the next
({swing}). Other meshes of one size (Gmsh seeds 1 to 4, `configs/sweeps/p_wave_seed.yaml`)
move it by at most {seed_width:.2f} percentage points ({seed_text}), so the size, not the
random seed, sets the pattern (figure: `figures/accuracy_p_wave_seed.png`). A strip four times
as wide (`configs/sweeps/p_wave_width.yaml`, the probe lines lengthened with it) gives
{width_text}: the error belongs to the particular layout Gmsh makes of one domain at one size
(how the rows of triangles fall between the probes; a linear triangle's stiffness along x
depends on its shape and orientation), not to a smooth function of h. Observed convergence:

- least squares of log|error| against log h over all sizes: **order {p:.2f}**
  (|error| = {np.exp(log_c):.3g} h^{p:.2f}, h in m; it puts 2 % at h = {1e3 * h_fit:.1f} mm);
- of the worst error at or below each size (the envelope): **order {p_env:.2f}**.

Both are below the second order of the scheme's dispersion error on a regular mesh; the
irregularity of the unstructured mesh dominates at these sizes.

![convergence](figures/accuracy_p_wave_convergence.png)
![error against wall time, element size](figures/accuracy_p_wave_h.png)

## Error against the time-step safety factor
{table(s_rows, ["geometry.mesh.size", "time.safety"])}

{safety_text}

Below the stable limit the step costs little accuracy (the spatial error dominates), while
the number of steps falls in inverse proportion to the safety factor. At safety 1, the
stable limit of the smallest triangle itself, the error jumps; the scheme there carries the
mesh's highest frequencies undamped, which is our reading of the jump, not a separate
measurement. A safety of 0.8 needs 0.5/0.8 = 0.63 times the steps of the default 0.5 at about
the same error here; the default keeps its margin for the nonlinear, damaged and contact
scenes, whose stiffness changes during the run.

![error against wall time, safety](figures/accuracy_p_wave_safety.png)

## The Brazilian disc: tensile strength against element size (safety 0.5)
`configs/verification/brazilian_disc.yaml`: the disc of `configs/brazilian_disc.yaml`
(D = 50 mm, loading arcs of 12 degrees closing at 0.1 m/s, crack elements everywhere, mixed-mode
law with f_t = 5 MPa, G_I = 10 J/m^2, penalty 10 E), built from the native geometry (a disc with
two named arcs and the loaded diameter embedded as a polyline) so that h can vary. The
`brazilian_strength_probe` monitor reads the internal force on the arcs' nodes in every step
(in the events stage, before any load adds to the force arrays), keeps the peak load P, and
compares 2P/(pi D t) with f_t.

{brazilian_table(b_rows, ["geometry.mesh.size"])}

Every size is within the 15 % of issue 3, but the error does not vanish as h falls: it lies
between {100 * berr.min():+.2f} % and {100 * berr.max():+.2f} % and {b_trend} from the coarsest to the finest mesh
({100 * berr[int(np.argmax(bh))]:+.2f} % at {b_rows[int(np.argmax(bh))]["geometry.mesh.size"]}, {100 * berr[finest]:+.2f} % at {b_rows[finest]["geometry.mesh.size"]}). The closed form
2P/(pi D t) = f_t is that of a brittle elastic disc; this rock's cohesive zone has the
characteristic length l_ch = E G_I / f_t^2 = {1e3 * l_ch:.0f} mm against D = 50 mm, so the
cohesive model carries a peak load above the brittle one (a size effect, not a discretisation
error), and the mesh converges to the model's value, not to f_t. The discretisation part is the
difference from the finest mesh (orange in the figure): least squares of its log against log h
over the coarser sizes gives **order {bp:.2f}**, on few points and not monotone, so read it as
a trend. Recommended: {b_recommendation}.

![Brazilian convergence](figures/accuracy_brazilian_convergence.png)
![Brazilian error against wall time](figures/accuracy_brazilian_h.png)

## The Brazilian disc against the time-step safety factor (h = 1.4 mm)
{brazilian_table(bs_sorted, ["time.safety"])}

Over safety {bs_sorted[0]["time.safety"]} to {bs_sorted[-1]["time.safety"]} the strength moves by {100 * bs_spread:.2f}
percentage points while the wall time falls from {float(bs_sorted[0]["wall_time_s"]):.2f} s to
{float(bs_sorted[-1]["wall_time_s"]):.2f} s: the loading is slow against the disc's transit time, so the
step size barely matters below the stable limit, up to the limit itself. (Before the kernel
combined the bulk and spring limits and counted two springs per node, its limit was 1.48 times
this one, and the same disc at safety 0.8 and 1 of it read +13.5 % and -17.9 % without any
instability error: `tests/kernel/test_time_step.cpp` now runs FDEM meshes at the limit and at 1.5
times it.)

![Brazilian error against wall time, safety](figures/accuracy_brazilian_safety.png)

## Fracture energy of a bedding plane against G_I
`configs/verification/fracture_bedding_tension.yaml`: a bar of 40 mm x 10 mm pulled apart
across a Mode I bedding plane (f_t = 3 MPa, G_I = 5 J/m^2, penalty 10 E = 300 GPa) in rock that
does not break. The bedding's law keeps the work its tractions do on each element
(`track_work: true`: the trapezoid rule on traction against separation at both ends, every
step), and the `fracture_energy_probe` monitor divides the work on the broken elements by their
length. The closed form is G_I; the law adds the pre-peak energy (2/3) f_t o_p with
o_p = 2 h f_t / p_n, which is lost too when an element breaks, so the error is
(4/3) h f_t^2 / (p_n G_I), first order in h (the test `tests/fracture/test_scenes.cpp` finds the
measured energy equal to G_I plus that term within 2e-5).

{energy_table(f_rows, ["geometry.mesh.size"])}

Least squares of log|error| against log h: **order {fp:.2f}** (|error| = {np.exp(flog_c):.3g} h^{fp:.2f}).
Recommended: {f_recommendation}. By the formula, a stiffer penalty lowers the error in
proportion, and the stable step with its square root (not swept here).

![fracture energy convergence](figures/accuracy_fracture_energy_convergence.png)
![fracture energy error against wall time](figures/accuracy_fracture_energy_h.png)

Against the safety factor (h = 1.25 mm):

{energy_table(fs_rows, ["time.safety"])}

From safety {fs_rows[0]["time.safety"]} to {fs_rows[-1]["time.safety"]} the energy moves by {100 * fs_spread:.4f} percentage points while
the wall time falls from {float(fs_rows[0]["wall_time_s"]):.2f} s to {float(fs_rows[-1]["wall_time_s"]):.2f} s.

![fracture energy error against wall time, safety](figures/accuracy_fracture_energy_safety.png)
{sneddon_text}{kgd_text}
## Recommended defaults
{recommendation}
Cost grows like h^-3 in 2-D (h^-2 triangles times h^-1 steps): halving h costs about eight
times the wall time.

## Running a sweep of your own
```yaml
# SWEEP.yaml
scene: ../verification/p_wave.yaml      # relative to this file
mode: grid                              # grid: every combination (default); zip: i-th values together
parameters:                             # dotted keys of the scene, as `crackle run --set` takes them
  geometry.mesh.size: [20 mm, 10 mm]    # a list of values ...
  time.safety: {{from: 0.2, to: 1.0, count: 5, scale: linear}}   # ... or a range (scale: linear | log)
```
`crackle sweep SWEEP.yaml [--out DIR] [--threads N] [--quiet]` runs each variant in
`DIR/variant_<k>/` (default `out/<sweep stem>`) and writes `DIR/sweep.csv`, one row per variant:
`variant`, the parameter values as written, `status` (`ok`, `unstable: ...`, `failed: ...`),
`steps`, `dt_s`, `triangles`, `crack_elements`, `wall_time_s`, `simulated_time_s` and, when the
scene has a monitor that reports `verification`, `quantity`, `measured`, `expected`, `error`
(relative, signed). `DIR/sweep.png` plots |error| against wall time, one line per combination
of the other parameters through the values of the last (`share/crackle/plot_sweep.py`, with
`/usr/bin/python3`). A bad sweep file, or a value the scene refuses, exits with status 2 and
names FILE:LINE:COLUMN; a variant that goes unstable or fails is recorded and the sweep goes
on, exiting 1 at the end.

The monitor of this study: `{{type: wave_speed_probe, material: rock, wave: p|s, component: x|y,
probes: [x_a, x_b], tolerance: 1e-6 m}}` (see `crackle plugins wave_speed_probe`).

## How the numbers were taken
- `scripts/accuracy.sh [BUILD_DIR]` runs `crackle sweep` on `configs/sweeps/p_wave_h.yaml`,
  `p_wave_safety.yaml`, `p_wave_seed.yaml`, `p_wave_width.yaml`, `brazilian_h.yaml`,
  `brazilian_safety.yaml`, `fracture_energy_h.yaml`, `fracture_energy_safety.yaml`, `sneddon_h.yaml` and `kgd_h.yaml` with
  `--threads 1` (each variant in
  `out/accuracy/<sweep>/variant_<k>/`), copies `sweep.csv` and `sweep.png` to
  `docs/figures/accuracy_<sweep>.*`, and rewrites this page with `scripts/accuracy_report.py`.
- Wall time is `summary.json`'s `wall_time_s` of each run: the time loop and its stages,
  meshing excluded. The machine ({platform.machine()}, 2 cores) is **shared with other builds
  and runs and noisy** (load average {os.getloadavg()[0]:.1f} when this page was written): wall times are
  indicative to a factor of about 2 and grow less smoothly than h^-3; the errors are
  deterministic (one mesh per size and seed; the measured speed at 5 mm is bit-identical
  with 1 and 2 threads).
- A monitor that writes a `verification` block puts any scene into `crackle sweep`'s CSV and
  figure without other changes.
"""
with open(md_path, "w") as f:
    f.write(text)
