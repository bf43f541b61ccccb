#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""How the stored test samples were made (rerun only to regenerate them; the tests never run it).

    /usr/bin/python3 compare/tests/data/make_samples.py SPH_RUN VOF_RUN

sph_sample/ and vof_sample/: run.json and every measurements CSV of a real run, trimmed to about
40 rows spread over the run (the layout is unchanged); sph_sample/particles/: 60 particles of one
snapshot of SPH_RUN, written as ASCII VTK XML; vof_sample/case/: a 4 x 3 cell ASCII polyMesh
written here in OpenFOAM's format, with alpha.water at t = 0.1 s (water in the left half).
"""
import json
import shutil
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
  SPDX-License-Identifier: BSD-3-Clause
  sample written by compare/tests/data/make_samples.py
\\*---------------------------------------------------------------------------*/
FoamFile
{{
    version     2.0;
    format      ascii;
    class       {cls};
    location    "{loc}";
    object      {obj};
}}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

"""


def trim_run(src, dst, rows=40):
    dst.mkdir(parents=True)
    info = json.loads((src / "run.json").read_text())
    info["measurements"] = [m for m in info["measurements"] if (src / m).is_file()]
    (dst / "run.json").write_text(json.dumps(info, indent=2) + "\n")
    (dst / "measurements").mkdir()
    for m in info["measurements"]:
        lines = (src / m).read_text().splitlines()
        keep = np.unique(np.linspace(1, len(lines) - 1, rows).astype(int))
        (dst / m).write_text("\n".join([lines[0]] + [lines[i] for i in keep]) + "\n")


def sample_particles(src_run, dst):
    import vtk
    files = sorted((src_run / "particles").glob("particles_*.vtp"))
    src = files[len(files) // 5]
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(str(src))
    r.Update()
    mask = vtk.vtkMaskPoints()  # every k-th point, keeps point data and field data
    mask.SetInputData(r.GetOutput())
    mask.SetOnRatio(max(1, r.GetOutput().GetNumberOfPoints() // 60))
    mask.GenerateVerticesOn()
    mask.SingleVertexPerCellOn()
    mask.Update()
    out = mask.GetOutput()
    out.SetFieldData(r.GetOutput().GetFieldData())
    (dst / "particles").mkdir()
    w = vtk.vtkXMLPolyDataWriter()
    w.SetFileName(str(dst / "particles" / "particles_000000.vtp"))
    w.SetInputData(out)
    w.SetDataModeToAscii()
    w.Write()
    t = out.GetFieldData().GetArray("TimeValue").GetValue(0)
    (dst / "particles" / "particles.pvd").write_text(
        '<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n  <Collection>\n'
        f'    <DataSet timestep="{t:.10g}" group="" part="0" file="particles_000000.vtp"/>\n'
        '  </Collection>\n</VTKFile>\n')


def write_mesh(case, nx=4, ny=3, lx=0.4, ly=0.3, depth=0.01):
    """A 2D blockMesh-like mesh: nx x ny hex cells, one cell deep (internal faces first)."""
    mesh = case / "constant" / "polyMesh"
    mesh.mkdir(parents=True)
    pid = lambda i, j, k: k * (nx + 1) * (ny + 1) + j * (nx + 1) + i  # noqa: E731
    cid = lambda i, j: j * nx + i  # noqa: E731
    pts = [(i * lx / nx, j * ly / ny, k * depth) for k in (0, 1) for j in range(ny + 1) for i in range(nx + 1)]
    faces, owner, neigh = [], [], []
    for j in range(ny):
        for i in range(nx):
            if i + 1 < nx:
                faces.append([pid(i + 1, j, 0), pid(i + 1, j + 1, 0), pid(i + 1, j + 1, 1), pid(i + 1, j, 1)])
                owner.append(cid(i, j)); neigh.append(cid(i + 1, j))  # noqa: E702
            if j + 1 < ny:
                faces.append([pid(i, j + 1, 0), pid(i, j + 1, 1), pid(i + 1, j + 1, 1), pid(i + 1, j + 1, 0)])
                owner.append(cid(i, j)); neigh.append(cid(i, j + 1))  # noqa: E702
    for j in range(ny):
        for i in range(nx):
            faces.append([pid(i, j, 0), pid(i, j + 1, 0), pid(i + 1, j + 1, 0), pid(i + 1, j, 0)])
            owner.append(cid(i, j))
            faces.append([pid(i, j, 1), pid(i + 1, j, 1), pid(i + 1, j + 1, 1), pid(i, j + 1, 1)])
            owner.append(cid(i, j))
    for j in range(ny):
        faces.append([pid(0, j, 0), pid(0, j, 1), pid(0, j + 1, 1), pid(0, j + 1, 0)]); owner.append(cid(0, j))  # noqa: E702
        faces.append([pid(nx, j, 0), pid(nx, j + 1, 0), pid(nx, j + 1, 1), pid(nx, j, 1)]); owner.append(cid(nx - 1, j))  # noqa: E702
    for i in range(nx):
        faces.append([pid(i, 0, 0), pid(i + 1, 0, 0), pid(i + 1, 0, 1), pid(i, 0, 1)]); owner.append(cid(i, 0))  # noqa: E702
        faces.append([pid(i, ny, 0), pid(i, ny, 1), pid(i + 1, ny, 1), pid(i + 1, ny, 0)]); owner.append(cid(i, ny - 1))  # noqa: E702
    write = lambda name, cls, items: (mesh / name).write_text(  # noqa: E731
        HEADER.format(cls=cls, loc="constant/polyMesh", obj=name) + f"\n{len(items)}\n(\n" + "\n".join(items) + "\n)\n")
    write("points", "vectorField", [f"({x:g} {y:g} {z:g})" for x, y, z in pts])
    write("faces", "faceList", [f"{len(f)}({' '.join(map(str, f))})" for f in faces])
    write("owner", "labelList", [str(o) for o in owner])
    write("neighbour", "labelList", [str(n) for n in neigh])
    (case / "0.1").mkdir()
    alpha = ["1" if (c % nx) < nx // 2 else "0" for c in range(nx * ny)]
    (case / "0.1" / "alpha.water").write_text(
        HEADER.format(cls="volScalarField", loc="0.1", obj="alpha.water")
        + "dimensions      [0 0 0 0 0 0 0];\n\ninternalField   nonuniform List<scalar> \n"
        + f"{len(alpha)}\n(\n" + "\n".join(alpha) + "\n)\n;\n\nboundaryField\n{\n}\n")


def main(sph_run, vof_run):
    for name in ("sph_sample", "vof_sample"):
        shutil.rmtree(HERE / name, ignore_errors=True)
    trim_run(Path(sph_run), HERE / "sph_sample")
    sample_particles(Path(sph_run), HERE / "sph_sample")
    trim_run(Path(vof_run), HERE / "vof_sample")
    write_mesh(HERE / "vof_sample" / "case")


if __name__ == "__main__":
    main(*sys.argv[1:3])
