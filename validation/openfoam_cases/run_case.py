# SPDX-License-Identifier: BSD-3-Clause
"""The steps of one VOF run: copy, mesh, check, set fields, solve, convert.

Kept apart from the command line (`run`) so that tests can call it. Every OpenFOAM program
runs inside OUTPUT/case (the run copy) and leaves its log there.
"""
import json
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

    if nprocs > 1:
        case_copy.set_subdomains(case, nprocs)
        log("run: decomposePar (%d)" % nprocs)
        run_foam(case, ["decomposePar", "-force"])
    log("run: interFoam to t = %g s" % end)
    wall = run_foam(case, ["interFoam"], nprocs=nprocs)
    if nprocs > 1:
        # the function objects already wrote postProcessing/ from the master; reconstruct the
        # last fields so that the case can be opened without the processor folders
        log("run: reconstructPar -latestTime")
        run_foam(case, ["reconstructPar", "-latestTime"])

    info = {
        "scene_config": cfg,
        "level": level,
        "end_time_s": end,
        "wall_s": wall,
        "threads": nprocs,
        "resolution_m": mesh_info.min_cell_edge(case, cfg["dimensions"]),
        "wet_layer": wet,
    }
    (case / "run_info.json").write_text(json.dumps(info, indent=2) + "\n")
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
