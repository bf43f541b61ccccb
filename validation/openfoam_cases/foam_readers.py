# SPDX-License-Identifier: BSD-3-Clause
"""Readers for OpenFOAM v1912 function-object output (postProcessing/<name>/...).

Layouts read here (as written by v1912):
  probes / patchProbes  postProcessing/<fo>/<startTime>/<field>: '#' header lines, then rows
                        `time v0 v1 ...`; a vector value is written `(x y z)`.
  forces                postProcessing/<fo>/<startTime>/force.dat: rows
                        `time (total xyz) (pressure xyz) (viscous xyz)`.
  sets (raw format)     postProcessing/<fo>/<time>/<set>_<field>.xy: rows `coord value`
                        (axis x, y, z or distance) or `x y z value` (axis xyz), one folder per
                        sampled time.
A restarted run has several <startTime> folders; their rows are merged, later ones winning.
"""
from pathlib import Path

import numpy as np


def _time_dirs(fo_dir):
    """Sub-folders of fo_dir whose names are times, as (time, path), sorted by time."""
    out = []
    for p in Path(fo_dir).iterdir():
        if p.is_dir():
            try:
                out.append((float(p.name), p))
            except ValueError:
                pass
    out.sort(key=lambda tp: tp[0])
    return out


def _numbers(line):
    """All numbers on a data line, parentheses dropped (vectors flattened)."""
    return [float(tok) for tok in line.replace("(", " ").replace(")", " ").split()]


def _merge_rows(rows):
    """Sort rows (lists starting with time) by time; for equal times keep the last one read."""
    by_time = {}
    for r in rows:
        by_time[r[0]] = r
    return [by_time[t] for t in sorted(by_time)]


def read_time_series(fo_dir, file_name):
    """Rows of a per-step file (probes field file, force.dat) merged over start-time folders.

    Returns an array of shape (n_times, 1 + n_values); column 0 is time.
    """
    rows = []
    for _, d in _time_dirs(fo_dir):
        path = d / file_name
        if not path.exists():
            continue
        for line in path.read_text().splitlines():
            s = line.strip()
            if not s or s.startswith("#"):
                continue
            rows.append(_numbers(s))
    if not rows:
        raise FileNotFoundError("no %s under %s" % (file_name, fo_dir))
    width = len(rows[0])
    rows = [r for r in rows if len(r) == width]  # a row cut short by a killed run is dropped
    return np.array(_merge_rows(rows), dtype=float)


def read_probe_locations(fo_dir, file_name):
    """The `# Probe i (x y z)` header points of a probes file, in order."""
    for _, d in _time_dirs(fo_dir):
        path = d / file_name
        if path.exists():
            pts = []
            for line in path.read_text().splitlines():
                if line.startswith("# Probe") and "(" in line:
                    pts.append(_numbers(line.split("(", 1)[1]))
            return pts
    raise FileNotFoundError("no %s under %s" % (file_name, fo_dir))


def read_force(fo_dir):
    """Total force on the patches: array (n_times, 4) = time, Fx, Fy, Fz."""
    data = read_time_series(fo_dir, "force.dat")
    return data[:, 0:4]


def read_set_series(fo_dir, set_name, field):
    """Sampled-set output over time: list of (time, coords, values).

    coords has shape (n_points, k) (k = 1 for a line with a single-axis coordinate, 3 for xyz),
    values has shape (n_points,). A time with an empty or missing file gives empty arrays.
    """
    out = []
    for t, d in _time_dirs(fo_dir):
        path = d / ("%s_%s.xy" % (set_name, field))
        if not path.exists():
            out.append((t, np.zeros((0, 1)), np.zeros(0)))
            continue
        arr = np.loadtxt(path, ndmin=2) if path.stat().st_size else np.zeros((0, 2))
        out.append((t, arr[:, :-1], arr[:, -1]))
    return out


def set_names(fo_dir, field):
    """Names of the sets written by a sets function object (from its first time folder)."""
    dirs = _time_dirs(fo_dir)
    if not dirs:
        raise FileNotFoundError("no sampled times under %s" % fo_dir)
    suffix = "_%s.xy" % field
    names = set()
    for _, d in dirs[: min(len(dirs), 5)]:
        names.update(p.name[: -len(suffix)] for p in d.glob("*" + suffix))
    return sorted(names)

