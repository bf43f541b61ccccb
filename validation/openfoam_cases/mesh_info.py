# SPDX-License-Identifier: BSD-3-Clause
"""Size and cost figures of a finished case, read from its logs and mesh (for run.json)."""
import re
from pathlib import Path

import numpy as np


def cells_from_checkmesh(case_dir):
    text = (Path(case_dir) / "log.checkMesh").read_text()
    m = re.search(r"^\s*cells:\s+(\d+)", text, re.M)
    if not m:
        raise ValueError("no `cells:` line in %s/log.checkMesh" % case_dir)
    return int(m.group(1))


def steps_from_log(case_dir):
    """Time steps taken: the `Time = ` lines interFoam prints once per step, summed over the
    logs of a resumed run (log.interFoam, log.interFoam.2, ...)."""
    return sum(len(re.findall(r"^Time = ", p.read_text(), re.M))
               for p in interfoam_logs(case_dir))


def interfoam_logs(case_dir):
    """A run's interFoam logs in segment order: log.interFoam, log.interFoam.2, ..."""
    case_dir = Path(case_dir)
    numbered = [(int(p.suffix[1:]), p) for p in case_dir.glob("log.interFoam.*")
                if p.suffix[1:].isdigit()]
    return ([case_dir / "log.interFoam"] if (case_dir / "log.interFoam").exists() else []) \
        + [p for _, p in sorted(numbered)]


def finished_writes(case_dir):
    """The time names whose step an interFoam log shows finished, so that a field folder of
    that name was written whole: interFoam writes at the end of the step, before its
    `ExecutionTime` line, and a run killed between them leaves a folder with truncated files.
    With several ranks each writes its own folder and only the master logs, so a step counts
    only once a later line of the log needs every rank (the next step's Courant number,
    a global reduction, or `End`)."""
    done = set()
    for log_path in interfoam_logs(case_dir):
        text = log_path.read_text(errors="replace")
        procs = re.search(r"^nProcs\s*:\s*(\d+)", text, re.M)
        parallel = procs is not None and int(procs.group(1)) > 1
        steps = list(re.finditer(r"^Time = (\S+)\s*$", text, re.M))
        for k, step in enumerate(steps):
            tail = text[step.end(): steps[k + 1].start() if k + 1 < len(steps) else len(text)]
            if "ExecutionTime =" not in tail:
                continue
            if parallel and k + 1 == len(steps) and not re.search(r"^End\s*$", tail, re.M):
                continue
            done.add(step.group(1))
    return done


def engine_version(case_dir):
    text = (Path(case_dir) / "log.interFoam").read_text()
    # v1912 log header: "Build  : OPENFOAM=1912 patch=200626"
    m = re.search(r"OPENFOAM=(\d+)", text) or re.search(r"Version:\s*v?(\d{4})", text)
    return "OpenFOAM v%s" % (m.group(1) if m else "1912")


def min_cell_edge(case_dir, dimensions):
    """Smallest cell edge [m] of a Cartesian (blockMesh) mesh: the smallest gap between distinct
    point coordinates along each non-empty axis (2D: x and y; the one-cell depth is not an edge
    of the resolution)."""
    text = (Path(case_dir) / "constant" / "polyMesh" / "points").read_text()
    # skip the FoamFile header block: the points list starts after its count line
    m = re.search(r"^\d+\s*\n\(\s*\n", text, re.M)
    body = text[m.end():]
    pts = np.array([[float(v) for v in line.strip()[1:-1].split()]
                    for line in body.splitlines() if line.startswith("(")])
    edges = []
    for axis in range(dimensions):
        u = np.unique(np.round(pts[:, axis], 9))
        edges.append(np.min(np.diff(u)))
    return float(min(edges))


def log_segment(log_path):
    """The part of a run an interFoam log covers, for a segment that was cut off (no wall time
    recorded by `run`): start time (`Create mesh for time =`), the last time step reached,
    the last `ClockTime` [s] and the ranks (`nProcs`). None for a log that never started its
    time loop."""
    text = Path(log_path).read_text(errors="replace")
    start = re.search(r"^Create mesh for time = (\S+)", text, re.M)
    times = re.findall(r"^Time = (\S+)", text, re.M)
    clocks = re.findall(r"ClockTime = (\S+) s", text)
    if not (start and times and clocks):
        return None
    procs = re.search(r"^nProcs\s*:\s*(\d+)", text, re.M)
    return {"from_s": float(start.group(1)), "to_s": float(times[-1]),
            "wall_s": float(clocks[-1]), "threads": int(procs.group(1)) if procs else 1,
            "cut_off": True}
