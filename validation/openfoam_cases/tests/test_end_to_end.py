# SPDX-License-Identifier: BSD-3-Clause
"""The level-1 dam break runs with its one command (full 1 s, about 15-20 s on 2 cores) and
yields every measurement with plausible values; the command refuses bad arguments."""
import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import martin_moyce
import run_case
from conftest import CASES

RUN = str(CASES / "run")


def run_cmd(*args):
    return subprocess.run([sys.executable, RUN] + list(args), capture_output=True, text=True)


def load(path):
    with open(path) as f:
        header = f.readline().strip()
    return header, np.genfromtxt(path, delimiter=",", skip_header=1)


@pytest.fixture(scope="module")
def dam_break_l1(tmp_path_factory, openfoam):
    out = tmp_path_factory.mktemp("vof") / "dam_break_L1"
    proc = run_cmd("dam_break_obstacle_2d", "--level", "1", "--output", str(out))
    assert proc.returncode == 0, proc.stderr + proc.stdout
    return out


def test_run_json(dam_break_l1):
    run = json.loads((dam_break_l1 / "run.json").read_text())
    assert run["method"] == "vof" and run["scene"] == "dam_break_obstacle_2d"
    assert run["cells"] == 2268 and run["level"] == 1 and run["end_time_s"] == 1.0
    assert 1000 < run["steps"] < 5000
    assert run["wall_s"] > 0 and run["threads"] == 1
    assert run["measurements"] == ["measurements/surge_front.csv", "measurements/pressure.csv",
                                   "measurements/force.csv", "measurements/gauges.csv"]
    assert (dam_break_l1 / "case" / "log.interFoam").exists()


def test_every_measurement_written(dam_break_l1):
    m = dam_break_l1 / "measurements"
    for name, header in (("surge_front", "time [s],x_front [m]"),
                         ("pressure", "time [s],P1 [Pa],P2 [Pa],P3 [Pa],P4 [Pa],P5 [Pa],P6 [Pa]"),
                         ("force", "time [s],Fx [N],Fy [N]"),
                         ("gauges", "time [s],H1 [m],H2 [m]")):
        got, data = load(m / (name + ".csv"))
        assert got == header
        assert np.all(np.diff(data[:, 0]) > 0), name   # rows in increasing time
        assert data[-1, 0] == pytest.approx(1.0, abs=1e-3), name


def test_front_moves_and_reaches_the_obstacle(dam_break_l1):
    _, d = load(dam_break_l1 / "measurements" / "surge_front.csv")
    t, x = d[:, 0], d[:, 1]
    assert x[0] == pytest.approx(0.146, abs=0.01)          # the column's foot at release
    before = t < 0.11
    assert np.all(np.diff(x[before]) > -1e-3)               # monotone before the obstacle
    assert np.max(x[t < 0.2]) == pytest.approx(0.292, abs=0.002)
    assert np.max(x) > 0.55                                 # later it reaches the right wall


def test_pressure_and_force_at_impact(dam_break_l1):
    _, p = load(dam_break_l1 / "measurements" / "pressure.csv")
    assert np.all(np.isfinite(p))
    impact = (p[:, 0] > 0.12) & (p[:, 0] < 0.2)
    peak = np.max(p[impact, 1:4], axis=0)
    assert np.all(peak > 2000) and np.all(peak < 10000)     # stagnation of a ~2.5 m/s surge
    assert np.all(np.abs(p[p[:, 0] < 0.1, 4:]) < 20)        # right wall still in air
    _, f = load(dam_break_l1 / "measurements" / "force.csv")
    assert 100 < np.max(f[:, 1]) < 400                      # N per metre of span


def test_gauges(dam_break_l1):
    _, g = load(dam_break_l1 / "measurements" / "gauges.csv")
    assert 0.2 < g[0, 1] < 0.3                               # H1 inside the column at release
    assert np.isnan(g[0, 2])                                 # H2 dry
    assert np.nanmax(g[:, 2]) > 0.02                         # and wetted later


def test_martin_moyce_within_5_percent(dam_break_l1):
    _, d = load(dam_break_l1 / "measurements" / "surge_front.csv")
    fit = martin_moyce.fit_shift(d[:, 0], d[:, 1], a=0.1461, x_max=0.292)
    assert 0 < fit["shift"] <= 0.5
    assert fit["max_rel_error"] < 0.05


def test_case_source_stays_pristine(dam_break_l1):
    src = CASES / "dam_break_obstacle_2d"
    for p in ("0", "constant/polyMesh", "postProcessing", "log.interFoam"):
        assert not (src / p).exists(), p


def test_non_empty_output_is_refused(dam_break_l1):
    proc = run_cmd("dam_break_obstacle_2d", "--level", "1", "--output", str(dam_break_l1))
    assert proc.returncode != 0 and "not empty" in proc.stderr


@pytest.mark.parametrize("args, message", [
    (["no_such_case", "--level", "1", "--output", "x"], "invalid choice"),
    (["wall_impact_2d", "--level", "4", "--output", "x"], "has levels"),
    (["dam_break_obstacle_2d", "--level", "0", "--output", "x"], "must be >= 1"),
    (["dam_break_obstacle_2d", "--level", "1"], "--output"),
    (["dam_break_obstacle_2d", "--level", "1", "--output", "x", "--parallel", "two"], "not an integer"),
    (["dam_break_obstacle_2d", "--level", "1", "--output", "x", "--end-time", "-1"], "must be > 0"),
    (["dam_break_obstacle_2d", "--level", "1", "--output", "x", "--wet-layer", "on"], "wet layer"),
    (["dam_break_obstacle_2d", "--level", "1", "--output", str(CASES)], "case sources"),
])
def test_bad_arguments(args, message):
    proc = run_cmd(*args)
    assert proc.returncode != 0
    assert message in proc.stderr


def test_resume_continues_a_cut_off_run(tmp_path, openfoam):
    """A run stopped at 0.05 s and resumed to 0.1 s holds one merged record to 0.1 s, both
    segments, and the steps of both logs; the first segment's files are kept."""
    out = tmp_path / "cut"
    first = run_cmd("dam_break_obstacle_2d", "--level", "1", "--output", str(out),
                    "--end-time", "0.05")
    assert first.returncode == 0, first.stderr
    steps_first = json.loads((out / "run.json").read_text())["steps"]
    proc = run_cmd("dam_break_obstacle_2d", "--level", "1", "--output", str(out), "--resume",
                   "--end-time", "0.1")
    assert proc.returncode == 0, proc.stderr + proc.stdout
    run = json.loads((out / "run.json").read_text())
    assert run["end_time_s"] == 0.1
    assert [(s["from_s"], s["to_s"]) for s in run["segments"]] == [(0.0, 0.05), (0.05, 0.1)]
    assert run["wall_s"] == pytest.approx(sum(s["wall_s"] for s in run["segments"]), abs=1e-3)
    assert run["steps"] > steps_first
    assert (out / "case" / "log.interFoam").exists() and (out / "case" / "log.interFoam.2").exists()
    _, d = load(out / "measurements" / "surge_front.csv")
    assert np.all(np.diff(d[:, 0]) > 0)
    assert d[0, 0] == pytest.approx(0.0, abs=1e-3) and d[-1, 0] == pytest.approx(0.1, abs=1e-3)
    again = run_cmd("dam_break_obstacle_2d", "--level", "1", "--output", str(out), "--resume",
                    "--end-time", "0.1")
    assert again.returncode != 0 and "nothing to do" in again.stderr


def test_resume_after_the_run_was_killed(tmp_path, openfoam):
    """A run killed mid-solve (as at the end of a session) is continued from its latest whole
    write; the killed segment is recorded from its log (cut_off), so its wall time is counted
    and its log is not overwritten. The kill is made to land inside the latest write (its
    step's log cut before `ExecutionTime`, a field file cut in half), which a real kill hits
    only now and then: that folder is set aside and the run goes on from the write before."""
    out = tmp_path / "killed"
    proc = subprocess.Popen([sys.executable, RUN, "dam_break_obstacle_2d", "--level", "1",
                             "--output", str(out), "--end-time", "0.3"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    deadline = time.monotonic() + 120
    # the field file, not only the folder: interFoam writes a time's fields one after another
    while not (out / "case" / "0.1" / "alphaPhi0.water").is_file() and time.monotonic() < deadline:
        assert proc.poll() is None, "the run ended before it could be killed"
        time.sleep(0.2)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    case = out / "case"
    assert (case / "0.1").is_dir() and not (out / "run.json").exists()
    (_, before), (_, cut) = run_case.time_folders(case)[-2:]
    log = case / "log.interFoam"
    text = log.read_text()
    step = text.index("\nTime = %s\n" % cut)
    if "ExecutionTime" in text[step:]:
        log.write_text(text[:step + text[step:].index("ExecutionTime")])
    field = case / cut / "alphaPhi0.water"
    # a later write the kill caught before this field: cut already, left empty
    part = field.read_bytes()[: field.stat().st_size // 2] if field.exists() else b""
    field.write_bytes(part)
    killed_log = log.read_text()

    resumed = run_cmd("dam_break_obstacle_2d", "--level", "1", "--output", str(out), "--resume",
                      "--end-time", "0.3")
    assert resumed.returncode == 0, resumed.stderr + resumed.stdout
    assert "%s was cut off while written" % cut in resumed.stdout + resumed.stderr
    assert (case / "cut_off_writes" / cut / "alphaPhi0.water").read_bytes() == part
    assert field.stat().st_size > len(part) and field.read_text().rstrip().endswith("//")
    run = json.loads((out / "run.json").read_text())
    first, second = run["segments"]
    assert first["cut_off"] and first["from_s"] == 0.0 and first["to_s"] >= 0.1
    assert second["from_s"] == pytest.approx(float(before)) and second["to_s"] == 0.3
    assert "cut_off" not in second
    assert run["wall_s"] == pytest.approx(first["wall_s"] + second["wall_s"], abs=1e-3)
    assert log.read_text() == killed_log
    _, d = load(out / "measurements" / "surge_front.csv")
    assert np.all(np.diff(d[:, 0]) > 0)
    assert d[0, 0] == pytest.approx(0.0, abs=1e-3) and d[-1, 0] == pytest.approx(0.3, abs=1e-3)


@pytest.mark.parametrize("args, message", [
    (["--level", "1", "--resume"], "no case/run_info.json"),
    (["--level", "2", "--resume"], "holds dam_break_obstacle_2d level 1"),
    (["--level", "1", "--resume", "--overwrite"], "no --overwrite"),
])
def test_bad_resume(dam_break_l1, args, message):
    target = dam_break_l1 if "holds" in message or "overwrite" in message else dam_break_l1 / "none"
    proc = run_cmd("dam_break_obstacle_2d", "--output", str(target), *args)
    assert proc.returncode != 0
    assert message in proc.stderr
