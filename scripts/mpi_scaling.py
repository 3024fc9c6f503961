#!/usr/bin/python3
"""Strong and weak scaling across MPI ranks on this machine (docs/performance.md, "Across MPI
ranks"): the Brazilian disc without its probe to 0.15 ms, one thread a rank, at 0.7 mm on one rank,
at 0.5 mm (twice the triangles) on one and on RANKS ranks; prints each run's wall time, its
triangle-steps per second per rank, rank 0's stage seconds and the halo's share.

usage: mpi_scaling.py CRACKLE OUT_DIR [RANKS]   (a -DCRACKLE_MPI=ON build; quiet machine)"""
import json
import os
import subprocess
import sys

crackle, out = sys.argv[1], sys.argv[2]
ranks = int(sys.argv[3]) if len(sys.argv) > 3 else 2
root = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
scene = os.path.join(root, "configs", "verification", "brazilian_disc.yaml")
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_rmaps_base_oversubscribe="1")
runs = [("1 rank, 0.7 mm", 1, "0.7mm"), ("1 rank, 0.5 mm", 1, "0.5mm"), (f"{ranks} ranks, 0.5 mm", ranks, "0.5mm")]
print("| run | triangles | steps | wall (s) | M triangle-steps/s per rank | rank 0: bulk / cracks / other / halo (s) |")
print("| --- | ---: | ---: | ---: | ---: | --- |")
for name, n, size in runs:
    folder = os.path.join(out, name.replace(" ", "_").replace(",", "").replace(".", ""))
    cmd = [crackle, "run", scene, "--out", folder, "--quiet", "--threads", "1", "--set", "monitors=[]",
           "--set", "time.end=0.15 ms", "--set", f"geometry.mesh.size={size}"]
    if n > 1:
        cmd = ["mpirun", "--oversubscribe", "-np", str(n)] + cmd
    subprocess.run(cmd, check=True, env=env)
    with open(os.path.join(folder, "summary.json")) as f:
        s = json.load(f)
    t, steps, wall = s["counts"]["triangles"], s["steps"], s["wall_time_s"]
    st = s["stage_seconds"]
    print(f"| {name} | {t} | {steps} | {wall:.2f} | {t * steps / wall / n / 1e6:.1f} | "
          f"{st['bulk']:.2f} / {st['cracks']:.2f} / {st['other']:.2f} / {st.get('halo', 0.0):.2f} |")
