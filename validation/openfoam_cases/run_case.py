# SPDX-License-Identifier: BSD-3-Clause
"""The steps of one VOF run: copy, mesh, check, set fields, solve, convert.

Kept apart from the command line (`run`) so that tests can call it. Every OpenFOAM program
runs inside OUTPUT/case (the run copy) and leaves its log there.
"""
import json
import re
import shutil
from pathlib import Path

import case_copy
import foam_to_results
import mesh_info
from foam_exec import FoamError, require_programs, run_foam

HERE = Path(__file__).resolve().parent
SCENES = ("dam_break_obstacle_2d", "wall_impact_2d", "tall_column_3d")


def load_scene(name):
    return json.loads((HERE / name / "scene.json").read_text())


def wet_layer_wanted(cfg, level, choice):
    """Whether to put the scene's thin wet floor layer in: `auto` follows scene.json
    (from the first level whose cells resolve the layer), `on`/`off` force it."""
    layer = cfg.get("wet_layer")
    if layer is None:
        return False
    if choice == "auto":
        return level >= layer["from_level"]
    return choice == "on"


def mesh_case(cfg, case, log=print):
    """Mesh the run copy (blockMesh, and topoSet/subsetMesh for the 3D column) and check it.
    Returns the number of cells. Raises FoamError when checkMesh is not satisfied."""
    for cmd in cfg["mesh_commands"]:
        log("run: " + " ".join(cmd))
        run_foam(case, cmd)
    log("run: checkMesh")
    run_foam(case, ["checkMesh"])
    if "Mesh OK." not in (Path(case) / "log.checkMesh").read_text():
        raise FoamError("checkMesh found problems, see %s/log.checkMesh" % case)
    return mesh_info.cells_from_checkmesh(case)


def prepare_case(scene, level, case, end_time):
    """Copy the template to `case` and apply the level and end time."""
    case_copy.copy_template(HERE / scene, case)
    case_copy.scale_mesh_level(case, level)
    case_copy.set_end_time(case, end_time)


def run_case(scene, level, output, nprocs=1, end_time=None, wet_layer="auto", log=print):
    cfg = load_scene(scene)
    output = Path(output)
    case = output / "case"
    end = cfg["end_time_s"] if end_time is None else end_time
    wet = wet_layer_wanted(cfg, level, wet_layer)
    require_programs(["blockMesh", "checkMesh", "setFields", "interFoam"]
                     + (["decomposePar", "reconstructPar", "mpirun"] if nprocs > 1 else []))

    log("run: %s level %d -> %s" % (scene, level, case))
    prepare_case(scene, level, case, end)
    mesh_case(cfg, case, log)

    case_copy.initial_fields(case)
    set_fields = ["setFields"]
    if wet:
        set_fields += ["-dict", cfg["wet_layer"]["dict"]]
    log("run: " + " ".join(set_fields))
    run_foam(case, set_fields)

    info = {
        "scene_config": cfg,
        "level": level,
        "end_time_s": end,
        "wall_s": None,   # filled in when interFoam returns; None marks a run cut off
        "threads": nprocs,
        "resolution_m": mesh_info.min_cell_edge(case, cfg["dimensions"]),
        "wet_layer": wet,
    }
    # written before solving, so that a run cut off mid-way can be continued with --resume
    info_path = case / "run_info.json"
    info_path.write_text(json.dumps(info, indent=2) + "\n")
    if nprocs > 1:
        case_copy.set_subdomains(case, nprocs)
        log("run: decomposePar (%d)" % nprocs)
        run_foam(case, ["decomposePar", "-force"])
    log("run: interFoam to t = %g s" % end)
    info["wall_s"] = run_foam(case, ["interFoam"], nprocs=nprocs)
    if nprocs > 1:
        # the function objects already wrote postProcessing/ from the master; reconstruct the
        # last fields so that the case can be opened without the processor folders
        log("run: reconstructPar -latestTime")
        run_foam(case, ["reconstructPar", "-latestTime"])
    info_path.write_text(json.dumps(info, indent=2) + "\n")
    log("run: converting function-object output")
    return foam_to_results.convert(output)


def time_folders(folder):
    """The numeric time folders directly in `folder`, as (time, name), in time order."""
    times = []
    for d in Path(folder).iterdir():
        try:
            times.append((float(d.name), d.name))
        except ValueError:
            pass
    return sorted(times)


def latest_whole_time(case, folders):
    """The latest of `folders` (time names) that holds a whole write: the initial one, which
    setFields wrote before run_info.json, or one whose step an interFoam log shows finished."""
    whole = mesh_info.finished_writes(case)
    kept = [name for k, name in enumerate(folders) if k == 0 or name in whole]
    return kept[-1] if kept else None


def set_aside_later_writes(case, start, log=print):
    """Move the time folders after `start` (in the case and in its processor folders) to
    case/cut_off_writes/: a run killed while writing leaves them part-written, and interFoam
    restarted from `latestTime` would read them. Moved, not deleted, so that nothing written
    is lost; a name already there gets a numbered suffix."""
    aside = Path(case) / "cut_off_writes"
    for folder in [Path(case)] + sorted(Path(case).glob("processor*")):
        for t, name in time_folders(folder):
            if t <= float(start):
                continue
            target = aside / folder.relative_to(case) / name
            n = 1
            while target.exists():
                n += 1
                target = target.with_name("%s.%d" % (name, n))
            target.parent.mkdir(parents=True, exist_ok=True)
            log("run: %s/%s was cut off while written (no finished step in the log); moved to %s"
                % (folder.name, name, target.relative_to(case)))
            (folder / name).rename(target)


def segment_log(n):
    """interFoam's log name for segment n (1-based): log.interFoam, log.interFoam.2, ..."""
    return "interFoam" if n == 1 else "interFoam.%d" % n


def recorded_segments(case, info):
    """The segments a run has had so far: those `run` recorded, then one per interFoam log it
    could not record because the run was cut off (read from the log: from, last time step,
    ClockTime, ranks; marked cut_off). A run never resumed is its first segment."""
    segments = info.get("segments")
    if segments is None:
        if info.get("wall_s") is not None:
            segments = [{"from_s": 0.0, "to_s": info["end_time_s"], "wall_s": info["wall_s"],
                         "threads": info["threads"]}]
        else:
            segments = []
    while True:
        n = len(segments) + 1
        log_path = Path(case) / ("log." + segment_log(n))
        if not log_path.exists():
            return segments
        segment = mesh_info.log_segment(log_path)
        if segment is None:   # cut off before its first time step: nothing to count
            segment = {"from_s": None, "to_s": None, "wall_s": 0.0, "threads": 1,
                       "cut_off": True}
        segments.append(segment)


def resume_case(output, scene, level, nprocs=1, end_time=None, log=print):
    """Continue the run of `scene` at `level` in OUTPUT (made by run_case, stopped early or cut
    off) from its latest written time to end_time (default: the scene's end time), then convert
    it again.

    OpenFOAM's own restart: controlDict gets `startFrom latestTime`; the function objects write
    new postProcessing/<fo>/<t0>/ folders, which the readers merge. Each segment's interFoam
    log is kept (log.interFoam, log.interFoam.2, ...); wall time and steps are their sums."""
    output = Path(output).resolve()
    case = output / "case"
    info_path = case / "run_info.json"
    if not info_path.exists():
        raise ValueError("--resume: %s holds no run of `run` (no case/run_info.json)" % output)
    info = json.loads(info_path.read_text())
    cfg = info["scene_config"]
    if cfg["scene"] != scene or info["level"] != level:
        raise ValueError("--resume: %s holds %s level %d, not %s level %d"
                         % (output, cfg["scene"], info["level"], scene, level))
    end = cfg["end_time_s"] if end_time is None else end_time
    require_programs(["interFoam"]
                     + (["decomposePar", "reconstructPar", "mpirun"] if nprocs > 1 else [])
                     + (["reconstructPar"] if (case / "processor0").is_dir() else []))
    if (case / "processor0").is_dir():
        # a parallel run cut off before its own reconstructPar: bring its last whole time back
        written = [name for _, name in time_folders(case / "processor0")]
        both = sorted({(float(n), n) for n in written + [n for _, n in time_folders(case)]})
        start = latest_whole_time(case, [name for _, name in both])
        if start is not None and start in written and not (case / start).is_dir():
            log("run: reconstructPar -time %s" % start)
            run_foam(case, ["reconstructPar", "-time", start])
    start = latest_whole_time(case, [name for _, name in time_folders(case)])
    if start is not None:
        set_aside_later_writes(case, start, log)
    if start is None or float(start) >= end - 1e-12:
        raise ValueError("--resume: %s has nothing to do (latest time %s, end time %g s)"
                         % (case, start, end))
    control = case / "system" / "controlDict"
    text, n = re.subn(r"^startFrom\s+\w+\s*;", "startFrom       latestTime;",
                      control.read_text(), flags=re.M)
    if n != 1:
        raise ValueError("%s: expected one `startFrom` entry" % control)
    control.write_text(text)
    case_copy.set_end_time(case, end)
    segments = recorded_segments(case, info)
    log_name = segment_log(len(segments) + 1)
    if nprocs > 1:
        case_copy.set_subdomains(case, nprocs)
        log("run: decomposePar -latestTime (%d)" % nprocs)
        run_foam(case, ["decomposePar", "-force", "-latestTime"])
    log("run: interFoam from t = %s to t = %g s" % (start, end))
    wall = run_foam(case, ["interFoam"], log_name=log_name, nprocs=nprocs)
    if nprocs > 1:
        log("run: reconstructPar -latestTime")
        run_foam(case, ["reconstructPar", "-latestTime"])
    segments.append({"from_s": float(start), "to_s": end, "wall_s": wall, "threads": nprocs})
    info.update(segments=segments, end_time_s=end, wall_s=sum(s["wall_s"] for s in segments),
                threads=max(s["threads"] for s in segments))
    info_path.write_text(json.dumps(info, indent=2) + "\n")
    log("run: converting function-object output")
    return foam_to_results.convert(output)


def prepare_output(output, overwrite):
    """Refuse a non-empty OUTPUT unless overwrite; never let OUTPUT hold the case sources."""
    output = Path(output).resolve()
    if output == HERE or HERE in output.parents or output in HERE.parents:
        raise ValueError("--output %s would write into (or over) the case sources in %s"
                         % (output, HERE))
    if output.exists() and not output.is_dir():
        raise ValueError("--output %s exists and is not a folder" % output)
    if output.is_dir() and any(output.iterdir()):
        if not overwrite:
            raise ValueError("--output %s is not empty (use --overwrite to replace it)" % output)
        for p in output.iterdir():
            shutil.rmtree(p) if p.is_dir() and not p.is_symlink() else p.unlink()
    output.mkdir(parents=True, exist_ok=True)
    return output
