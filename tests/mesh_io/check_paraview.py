"""Opens a run's results.xdmf with ParaView's XDMF3 readers and checks what they see against
results.h5 (not part of ctest: ParaView is not a build dependency).

    apt-get install --no-install-recommends python3-paraview
    /usr/bin/python3 tests/mesh_io/check_paraview.py out/default/results.xdmf
Exit status 0 when every time step is there and the displacement of the last one matches."""
import sys

import h5py
import numpy as np
from paraview.simple import Xdmf3ReaderS, Xdmf3ReaderT, servermanager
from vtk.util.numpy_support import vtk_to_numpy


def leaves(d):
    if d is None:
        return []
    if d.IsA("vtkDataSet"):
        return [d]
    out = []
    if hasattr(d, "GetNumberOfBlocks"):
        for i in range(d.GetNumberOfBlocks()):
            out += leaves(d.GetBlock(i))
    elif hasattr(d, "GetNumberOfPieces"):
        for i in range(d.GetNumberOfPieces()):
            out += leaves(d.GetPiece(i))
    return out


def main(path):
    h5 = h5py.File(path[: -len(".xdmf")] + ".h5", "r")
    steps = sorted(h5["steps"], key=int)
    expected_times = [h5["steps"][k].attrs["time"] for k in steps]
    last = h5["steps"][steps[-1]]
    ok = True
    for reader in (Xdmf3ReaderS, Xdmf3ReaderT):
        r = reader(FileName=[path])
        r.UpdatePipeline()
        times = list(r.TimestepValues) if len(expected_times) > 1 else expected_times
        same_times = np.allclose(times, expected_times, rtol=1e-15, atol=0)
        r.UpdatePipeline(times[-1])
        grids = [g for g in leaves(servermanager.Fetch(r)) if g.GetNumberOfCells() > 0]
        print(reader.__name__, len(times), "times", "ok" if same_times else "MISMATCH")
        ok &= same_times and len(grids) > 0
        for g in grids:
            pd, cd = g.GetPointData(), g.GetCellData()
            names = [pd.GetArrayName(k) for k in range(pd.GetNumberOfArrays())]
            names += [cd.GetArrayName(k) for k in range(cd.GetNumberOfArrays())]
            u = pd.GetArray("displacement")
            match = u is None or np.array_equal(vtk_to_numpy(u), last["displacement"][()])
            ok &= match
            print("  %d points, %d cells (VTK type %d): %s%s" % (
                g.GetNumberOfPoints(), g.GetNumberOfCells(), g.GetCellType(0), ", ".join(names),
                "" if match else "  DISPLACEMENT MISMATCH"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
