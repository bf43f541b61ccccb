# SPDX-License-Identifier: BSD-3-Clause
"""The campaign workflow's job decisions (compare/workflow/run_job.py: skip, resume, run fresh or fail) on
fake run folders, and the inputs' fingerprint. No Snakemake and no solver runs."""
import json
import os
import shutil
import socket
import subprocess
import sys

import pytest

from conftest import HERE, write

ROOT = HERE.parent.parent
SCENE = "dam_break_obstacle_2d"
sys.path.insert(0, str(HERE.parent / "workflow"))
import run_job  # noqa: E402
from run_job import FAIL, FRESH, RESUME, SKIP  # noqa: E402


@pytest.fixture
def inputs(tmp_path):
    """A scene file and an engine binary, and the fingerprint of a run made from them."""
    scene = write(tmp_path / "in" / "scene.toml", "end_time = 1.0\n")
    engine = write(tmp_path / "in" / "surge", "build 1\n")
    command = [str(engine), "run", str(scene), "--output", "runs/x", "--set", "particle_spacing=0.004"]
    return scene, engine, command


def sph_folder(tmp_path, status, checkpoint=False):
    run = tmp_path / "runs" / "x"
    info = {"method": "sph", "threads": 2}
    if status is not None:
        info["status"] = status
    write(run / "run.json", json.dumps(info))
    if checkpoint:
        write(run / "checkpoint" / "state.bin", "x")
    return run


def test_fingerprint_names_the_engine_and_leaves_out_ranks_and_threads(inputs):
    scene, engine, command = inputs
    fp = run_job.fingerprint(run_job.strip_threads(command + ["--threads", "4"]), [scene, engine])
    assert fp["command"] == command and fp["engine"] == run_job.input_key(engine)
    assert fp["inputs"][run_job.input_key(scene)] == run_job.sha256(scene)
    vof = ["/usr/bin/python3", str(ROOT / "validation/openfoam_cases/run"), SCENE, "--level", "4",
           "--output", "runs/vof_L4"]
    fp = run_job.fingerprint(vof + ["--parallel", "2"], [scene])
    assert fp["command"] == vof[:1] + ["$ROOT/validation/openfoam_cases/run"] + vof[2:] and fp["engine"] is None


def test_sph_decisions(tmp_path, inputs):
    scene, engine, command = inputs
    fp = lambda: run_job.fingerprint(command, [scene, engine])  # noqa: E731
    recorded = fp()
    run = tmp_path / "runs" / "x"
    d = lambda rec=recorded: run_job.decide("sph", run, fp(), rec)  # noqa: E731
    assert d().action == FRESH and "no earlier run" in d().reason
    run.mkdir(parents=True)
    assert d().action == FRESH                                                  # an empty folder
    write(run / "measurements" / "pressure.csv", "time [s]\n")
    assert d().action == FRESH and "run.json" in d().reason                     # no run.json

    sph_folder(tmp_path, "completed")
    assert d().action == SKIP
    assert d(None).action == FRESH and "no record" in d(None).reason           # made from what?
    sph_folder(tmp_path, None)                                                  # surge before run state: done
    assert d().action == SKIP

    sph_folder(tmp_path, "interrupted", checkpoint=True)
    assert d().action == RESUME and "interrupted" in d().reason
    assert run_job.command_for(d(), "sph", command, run)[-1] == "--resume"
    sph_folder(tmp_path, "running", checkpoint=True)                            # killed hard (SIGKILL, node lost)
    assert d().action == RESUME and "still says running" in d().reason
    info = json.loads((run / "run.json").read_text())
    sleeper = subprocess.Popen(["sleep", "30"])                                 # a pid that is not surge
    try:
        (run / "run.json").write_text(json.dumps(dict(info, pid=sleeper.pid, host=socket.gethostname())))
        assert d().action == RESUME
        (run / "run.json").write_text(json.dumps(dict(info, pid=os.getpid(), host=socket.gethostname())))
        assert d().action == RESUME                                             # python, not surge
    finally:
        sleeper.kill()
    surge_like = tmp_path / "bin" / "surge"                                    # a live process named surge
    surge_like.parent.mkdir()
    shutil.copy("/bin/sleep", surge_like)
    live = subprocess.Popen([str(surge_like), "30"])
    try:
        (run / "run.json").write_text(json.dumps(dict(info, pid=live.pid, host=socket.gethostname())))
        assert d().action == FAIL and "still running" in d().reason
        (run / "run.json").write_text(json.dumps(dict(info, pid=live.pid, host="another-node")))
        assert d().action == RESUME                                             # can't tell: the lock guards
    finally:
        live.kill()
    (run / "checkpoint" / "state.bin").unlink()
    sph_folder(tmp_path, "interrupted")
    assert d().action == FRESH and "no checkpoint" in d().reason
    assert run_job.command_for(d(), "sph", command, run)[-1] == "--overwrite"

    for status in ("unstable", "stopped: unstable"):
        sph_folder(tmp_path, status)
        assert d().action == FAIL and "unstable" in d().reason

    # the scene changed: a completed or interrupted run with a checkpoint is offered to surge's --resume
    # (it continues a longer end_time, refuses anything else: then run_job runs it afresh)
    scene.write_text("end_time = 2.0\n")
    sph_folder(tmp_path, "completed", checkpoint=True)
    assert d().action == RESUME and run_job.input_key(scene) in d().reason
    sph_folder(tmp_path, "interrupted", checkpoint=True)
    assert d().action == RESUME
    shutil.rmtree(run / "checkpoint")
    sph_folder(tmp_path, "completed")
    assert d().action == FRESH and run_job.input_key(scene) in d().reason
    sph_folder(tmp_path, "unstable")
    assert d().action == FRESH
    # the engine changed: always afresh, whatever surge would say
    recorded = fp()
    engine.write_text("build 2\n")
    for status in ("completed", "interrupted", "running"):
        sph_folder(tmp_path, status, checkpoint=True)
        assert d(recorded).action == FRESH and run_job.input_key(engine) in d(recorded).reason
    # so did the command
    recorded = fp()
    command.append("--no-particles")
    sph_folder(tmp_path, "interrupted", checkpoint=True)
    assert d(recorded).action == FRESH and "command" in d(recorded).reason


def test_vof_decisions(tmp_path, inputs):
    scene, _, _ = inputs
    command = ["/usr/bin/python3", "run", SCENE, "--level", "2", "--output", "runs/v"]
    fp = lambda: run_job.fingerprint(command, [scene])  # noqa: E731
    recorded = fp()
    run = tmp_path / "runs" / "v"
    d = lambda rec=recorded: run_job.decide("vof", run, fp(), rec)  # noqa: E731
    assert d().action == FRESH
    write(run / "case" / "system" / "controlDict")
    assert d().action == FRESH and "before interFoam started" in d().reason      # meshing cut off
    write(run / "case" / "run_info.json", json.dumps({"end_time_s": 1.0, "wall_s": None}))
    (run / "case" / "0").mkdir()
    assert d().action == RESUME and "t = 0 s" in d().reason                      # cut off before 1st write
    (run / "case" / "0.35").mkdir()
    assert d().action == RESUME and "t = 0.35 s of 1 s" in d().reason
    assert run_job.command_for(d(), "vof", command, run)[-1] == "--resume"
    (run / "case" / "processor1" / "0.5").mkdir(parents=True)                    # a parallel run's later times
    assert "t = 0.5 s" in d().reason
    (run / "case" / "1").mkdir()
    assert d().action == FRESH and "nothing to resume" in d().reason             # cut off while converting
    write(run / "run.json", "{}")
    assert d().action == SKIP
    assert d(None).action == FRESH
    scene.write_text("changed\n")
    assert d().action == FRESH and "changed since it started" in d().reason
    # the ranks are no part of what a VOF run is: a level-4 run resumes on another count
    assert run_job.fingerprint(command + ["--parallel", "4"], [scene]) == fp()
