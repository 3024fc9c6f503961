"""Writes slivers.msh (Gmsh 4.1, ASCII): a 0.2 m x 0.02 m bar of 4 x 20 cells, 50 mm by 1 mm,
each cut into two triangles along alternating diagonals: every triangle has an aspect ratio
(longest edge over smallest altitude) of 50. Physical surface "rock"; curves "left", "right",
"bottom", "top". usage: make_slivers_msh.py > slivers.msh"""
nx, ny, lx, ly = 4, 20, 0.2, 0.02
node = lambda i, j: 1 + i + j * (nx + 1)
nodes = [(i * lx / nx, j * ly / ny) for j in range(ny + 1) for i in range(nx + 1)]
tris = []
for j in range(ny):
    for i in range(nx):
        a, b, c, d = node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)
        tris += [(a, b, c), (a, c, d)] if (i + j) % 2 == 0 else [(a, b, d), (b, c, d)]
curves = {  # tag: (name, edges)
    1: ("left", [(node(0, j + 1), node(0, j)) for j in range(ny)]),
    2: ("right", [(node(nx, j), node(nx, j + 1)) for j in range(ny)]),
    3: ("bottom", [(node(i, 0), node(i + 1, 0)) for i in range(nx)]),
    4: ("top", [(node(i + 1, ny), node(i, ny)) for i in range(nx)]),
}
box = {1: (0, 0, 0, ly), 2: (lx, 0, lx, ly), 3: (0, 0, lx, 0), 4: (0, ly, lx, ly)}
out = ["$MeshFormat", "4.1 0 8", "$EndMeshFormat", "$PhysicalNames", "5"]
out += ['1 %d "%s"' % (t, name) for t, (name, _) in curves.items()] + ['2 5 "rock"', "$EndPhysicalNames"]
out += ["$Entities", "0 4 1 0"]
out += ["%d %g %g 0 %g %g 0 1 %d 0" % ((t,) + box[t] + (t,)) for t in curves]
out += ["1 0 0 0 %g %g 0 1 5 4 1 2 3 4" % (lx, ly), "$EndEntities"]
n = len(nodes)
out += ["$Nodes", "1 %d 1 %d" % (n, n), "2 1 0 %d" % n] + [str(k + 1) for k in range(n)]
out += ["%.17g %.17g 0" % p for p in nodes] + ["$EndNodes"]
total = sum(len(e) for _, e in curves.values()) + len(tris)
out += ["$Elements", "%d %d 1 %d" % (len(curves) + 1, total, total)]
tag = 1
for t, (_, edges) in curves.items():
    out.append("1 %d 1 %d" % (t, len(edges)))
    for e in edges:
        out.append("%d %d %d" % ((tag,) + e))
        tag += 1
out.append("2 1 2 %d" % len(tris))
for tr in tris:
    out.append("%d %d %d %d" % ((tag,) + tr))
    tag += 1
out.append("$EndElements")
print("\n".join(out))
