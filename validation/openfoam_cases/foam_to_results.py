#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Convert a finished interFoam run into the results layout shared with SPH.

    /usr/bin/python3 foam_to_results.py OUTPUT     (OUTPUT/case is the OpenFOAM case)

writes OUTPUT/run.json and OUTPUT/measurements/*.csv as docs/results-layout.md defines them.
What to convert comes from OUTPUT/case/run_info.json, which `run` writes: the scene's
scene.json plus what only the run knows (level, wall time, MPI ranks, end time, resolution).
"""
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import foam_readers as rd  # noqa: E402
import measurements as ms  # noqa: E402
import mesh_info  # noqa: E402



def write_csv(path, headers, times, columns):
    """One header line, `time [s]` first, rows in increasing time, nan for undefined."""
    order = np.argsort(times, kind="stable")
    with open(path, "w") as f:
        f.write(",".join(["time [s]"] + headers) + "\n")
        for i in order:
            f.write(",".join(["%.9g" % times[i]] + ["%.9g" % c[i] for c in columns]) + "\n")


def convert_front(pp, spec, cfg):
    fo = pp / spec["function"]
    series = {n: rd.read_set_series(fo, n, spec["field"]) for n in rd.set_names(fo, spec["field"])}
    t, cols = ms.surge_front(series, spec["isovalue"])
    return ["x_front [m]"], t, cols


def convert_probes(pp, spec, cfg):
    parts = []
    for fo in spec["functions"]:
        data = rd.read_time_series(pp / fo, spec["field"])
        parts.append((data[:, 0], [data[:, j] for j in range(1, data.shape[1])]))
    t, cols = ms.merge_on_time(parts)
    if len(cols) != len(spec["columns"]):
        raise ValueError("%s: %d probe columns, scene.json names %d"
                         % (spec["field"], len(cols), len(spec["columns"])))
    return ["%s [%s]" % (c, spec["unit"]) for c in spec["columns"]], t, cols


def convert_force(pp, spec, cfg):
    data = rd.read_force(pp / spec["function"])
    # 2D: the mesh is one cell of depth span_m; the layout wants force per metre of span.
    scale = 1.0 / cfg["span_m"] if cfg["dimensions"] == 2 else 1.0
    cols = [data[:, 1 + k] * scale for k in range(len(spec["columns"]))]
    return ["%s [N]" % c for c in spec["columns"]], data[:, 0], cols


def convert_gauges(pp, spec, cfg):
    fo = pp / spec["function"]
    parts = []
    for name in spec["sets"]:
        parts.append(ms.gauge_height(rd.read_set_series(fo, name, spec["field"]), spec["isovalue"]))
    t, cols = ms.merge_on_time(parts)
    return ["%s [m]" % n for n in spec["sets"]], t, cols


def convert_velocity(pp, spec, cfg):
    fo = pp / spec["function"]
    u = rd.read_time_series(fo, "U")
    a = rd.read_time_series(fo, "alpha.water")
    t, (alpha,) = ms.merge_on_time([(a[:, 0], [a[:, 1 + spec["probe"]]])])
    idx = np.searchsorted(u[:, 0], t)
    comp = {"ux": 0, "uy": 1, "uz": 2}
    cols = [ms.masked_by_alpha(u[idx, 1 + 3 * spec["probe"] + comp[c]], alpha, spec["isovalue"])
            for c in spec["columns"]]
    return ["%s [m/s]" % c for c in spec["columns"]], t, cols


CONVERTERS = {"front": convert_front, "probes": convert_probes, "force": convert_force,
              "gauges": convert_gauges, "velocity": convert_velocity}


def convert(output_dir):
    output_dir = Path(output_dir)
    case = output_dir / "case"
    info = json.loads((case / "run_info.json").read_text())
    if info.get("wall_s") is None:
        raise ValueError("%s: the run was cut off before interFoam finished (run_info.json has "
                         "no wall_s); continue it with `run ... --resume`" % case)
    cfg = info["scene_config"]
    pp = case / "postProcessing"
    (output_dir / "measurements").mkdir(exist_ok=True)
    written = []
    for name, spec in cfg["measurements"].items():
        headers, t, cols = CONVERTERS[spec["kind"]](pp, spec, cfg)
        rel = "measurements/%s.csv" % name
        write_csv(output_dir / rel, headers, t, cols)
        written.append(rel)
    run = {
        "method": "vof",
        "scene": cfg["scene"],
        "engine": "interFoam",
        "engine_version": mesh_info.engine_version(case),
        "resolution_m": float("%.6g" % info["resolution_m"]),
        "resolution_label": "level %d" % info["level"],
        "level": info["level"],
        "cells": mesh_info.cells_from_checkmesh(case),
        "steps": mesh_info.steps_from_log(case),
        "end_time_s": info["end_time_s"],
        "wall_s": round(info["wall_s"], 3),
        "threads": info["threads"],
        "measurements": written,
    }
    if "segments" in info:   # a resumed run: from/to time, wall time and ranks of each part
        run["segments"] = info["segments"]
    (output_dir / "run.json").write_text(json.dumps(run, indent=2) + "\n")
    return run


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: foam_to_results.py OUTPUT   (OUTPUT/case is a finished run of `run`)")
    print(json.dumps(convert(sys.argv[1]), indent=2))
