# SPDX-License-Identifier: BSD-3-Clause
"""Minimal reader of an ASCII OpenFOAM case: cell centres and one scalar field at one time.

Only what the snapshot plots need (alpha.water on the cells), so no OpenFOAM installation is
required. A decomposed case (case/processor*/, as left by `run --parallel`, whose case/ then holds
only the last time) is read processor by processor and concatenated.
"""
import re
from pathlib import Path

import numpy as np

_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def _body(path):
    """Text after the FoamFile header, comments stripped."""
    text = Path(path).read_text()
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    m = re.search(r"FoamFile\s*\{[^}]*\}", text)
    return text[m.end():] if m else text


def _list_block(text, start=0):
    """(count, content) of the first 'N ( ... )' list at or after `start`."""
    m = re.compile(r"(\d+)\s*\(").search(text, start)
    if not m:
        raise ValueError("no list found")
    depth, i = 1, m.end()
    while depth:
        c = text[i]
        depth += (c == "(") - (c == ")")
        i += 1
    return int(m.group(1)), text[m.end():i - 1]


def read_points(mesh_dir):
    """Mesh points [m], shape (n, 3)."""
    n, content = _list_block(_body(Path(mesh_dir) / "points"))
    pts = np.array(re.findall(_NUMBER, content), float).reshape(-1, 3)
    if len(pts) != n:
        raise ValueError(f"{mesh_dir}/points: {len(pts)} points, header says {n}")
    return pts


def read_faces(mesh_dir):
    """Faces as lists of point labels."""
    n, content = _list_block(_body(Path(mesh_dir) / "faces"))
    faces = [list(map(int, f.split())) for f in re.findall(r"\d+\s*\(([^()]*)\)", content)]
    if len(faces) != n:
        raise ValueError(f"{mesh_dir}/faces: {len(faces)} faces, header says {n}")
    return faces


def read_labels(path):
    n, content = _list_block(_body(path))
    return np.array(content.split(), int)


def cell_centres(mesh_dir):
    """Cell centres [m], shape (cells, 3): the mean of the cell's face centres.

    Exact for the parallelepiped cells of blockMesh meshes, which is all the snapshots need.
    """
    mesh_dir = Path(mesh_dir)
    pts, faces = read_points(mesh_dir), read_faces(mesh_dir)
    owner, neighbour = read_labels(mesh_dir / "owner"), read_labels(mesh_dir / "neighbour")
    centres = np.array([pts[f].mean(axis=0) for f in faces])
    n_cells = int(max(owner.max(), neighbour.max() if neighbour.size else 0)) + 1
    total, count = np.zeros((n_cells, 3)), np.zeros(n_cells)
    for cells, fc in ((owner, centres), (neighbour, centres[:len(neighbour)])):
        np.add.at(total, cells, fc)
        np.add.at(count, cells, 1)
    return total / count[:, None]


def read_scalar_field(path, n_cells):
    """internalField of a volScalarField (uniform or nonuniform List<scalar>)."""
    body = _body(path)
    m = re.search(r"internalField\s+uniform\s+(" + _NUMBER + r")\s*;", body)
    if m:
        return np.full(n_cells, float(m.group(1)))
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>", body)
    if not m:
        raise ValueError(f"{path}: no ASCII internalField")
    n, content = _list_block(body, m.end())
    values = np.array(content.split(), float)
    if len(values) != n or n != n_cells:
        raise ValueError(f"{path}: {len(values)} values for {n_cells} cells")
    return values


def _parts(case):
    """The mesh parts of a case: its processor folders if decomposed, else the case itself."""
    case = Path(case)
    procs = sorted(case.glob("processor[0-9]*"), key=lambda p: int(p.name[9:]))
    return procs if procs else [case]


def _time_dirs(folder):
    out = {}
    for d in Path(folder).iterdir():
        try:
            out[float(d.name)] = d
        except ValueError:
            continue
    return out


def field_times(case, field="alpha.water"):
    """Times [s] at which every mesh part has the field (decomposed parts first, else case/)."""
    best = []
    for parts in (_parts(case), [Path(case)]):
        sets = [{t for t, d in _time_dirs(p).items() if (d / field).is_file()} for p in parts]
        times = sorted(set.intersection(*sets)) if sets else []
        if len(times) > len(best):
            best = times
    return best


def read_field_at(case, time, field="alpha.water", tolerance=1e-6):
    """(centres [m] (n, 3), values) of a field at a time [s]; None when that time is not written."""
    for parts in (_parts(case), [Path(case)]):
        centres, values = [], []
        for part in parts:
            match = [d for t, d in _time_dirs(part).items() if abs(t - time) <= tolerance]
            if not match or not (match[0] / field).is_file():
                break
            c = cell_centres(part / "constant" / "polyMesh")
            centres.append(c)
            values.append(read_scalar_field(match[0] / field, len(c)))
        else:
            return np.concatenate(centres), np.concatenate(values)
    return None
