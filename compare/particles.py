# SPDX-License-Identifier: BSD-3-Clause
"""Reader of SPH particle snapshots (OUTPUT/particles/particles_NNNNNN.vtp, VTK XML PolyData)."""
from pathlib import Path

import numpy as np

WALL_KIND = 2  # `kind` of wall particles (docs: 2 = wall particle)


def read_particles(path):
    """dict(time [s], points [m] (n, 3), pressure [Pa], kind) of one .vtp snapshot."""
    import vtk  # imported here: only snapshots need it
    from vtk.util.numpy_support import vtk_to_numpy
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    data = reader.GetOutput()
    if data is None or data.GetNumberOfPoints() == 0:
        raise ValueError(f"{path}: no particles")
    pd = data.GetPointData()
    out = {"points": vtk_to_numpy(data.GetPoints().GetData()).astype(float),
           "pressure": vtk_to_numpy(pd.GetArray("pressure")).astype(float),
           "kind": vtk_to_numpy(pd.GetArray("kind")).astype(int)}
    time = data.GetFieldData().GetArray("TimeValue")
    out["time"] = float(time.GetValue(0)) if time is not None else float("nan")
    return out


def snapshot_times(files):
    """Time [s] of each snapshot, from particles.pvd beside them (else read from each file)."""
    files = [Path(f) for f in files]
    if not files:
        return []
    pvd = files[0].parent / "particles.pvd"
    if pvd.is_file():
        import xml.etree.ElementTree as ET
        times = {d.get("file"): float(d.get("timestep")) for d in ET.parse(pvd).iter("DataSet")}
        if all(f.name in times for f in files):
            return [times[f.name] for f in files]
    return [read_particles(f)["time"] for f in files]


def nearest_snapshot(files, time):
    """(file, its time [s]) of the snapshot closest to `time` [s]; (None, nan) if there is none."""
    times = snapshot_times(files)
    if not times:
        return None, float("nan")
    k = int(np.argmin(np.abs(np.array(times) - time)))
    return Path(files[k]), times[k]
