# SPDX-License-Identifier: BSD-3-Clause
"""The report and campaign commands produce their files (on the stored samples; no solver runs)."""
import json
import subprocess
import sys

import pytest

import plots
from conftest import DATA, HERE

COMPARE = HERE.parent


def test_report_command_writes_everything(tmp_path):
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, str(COMPARE / "report"), str(DATA / "sph_sample"), str(DATA / "vof_sample"),
                        "--output", str(out)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    m = json.loads((out / "metrics.json").read_text())
    assert [e["method"] for e in m["runs"]] == ["sph", "vof"]
    for e in m["runs"]:
        for key in ("method", "scene", "resolution", "particles", "cells", "wall_s",
                    "front_rms_error_lab_m", "front_rms_error_vof_m", "sensors"):
            assert key in e
        for s in e["sensors"].values():
            assert set(s) >= {"peak_pa", "peak_time_s", "peak_rel_error_vof", "impulse_rel_error_vof"}
    assert m["runs"][1]["front_rms_error_vof_m"] == 0.0     # the reference against itself
    for png in ("front", "pressure", "force", "speed_vs_error", "snapshots"):
        assert (out / f"dam_break_obstacle_2d_{png}.png").stat().st_size > 1000
    text = (out / "report.md").read_text()
    assert "VOF fields missing" in text            # the sample case holds t = 0.1 s only
    assert "Reference: **VOF level 1**" in text
    # a second time: refused without --overwrite, done with it
    r = subprocess.run([sys.executable, str(COMPARE / "report"), str(DATA / "vof_sample"), "--output", str(out)],
                       capture_output=True, text=True)
    assert r.returncode != 0 and "not empty" in r.stderr
    r = subprocess.run([sys.executable, str(COMPARE / "report"), str(DATA / "vof_sample"), "--output", str(out),
                        "--overwrite"], capture_output=True, text=True)
    assert r.returncode == 0 and len(json.loads((out / "metrics.json").read_text())["runs"]) == 1


def test_pareto_front():
    pts = [(10, 3.0), (20, 1.0), (15, 4.0), (100, 0.5), (50, 2.0)]
    assert plots.pareto_front(pts) == [0, 1, 3]


def test_campaign_dry_run_and_refusals(tmp_path):
    r = subprocess.run([sys.executable, str(COMPARE / "campaign"), "--preset", "demo", "--output", str(tmp_path / "c"),
                        "--dry-run"], capture_output=True, text=True)
    assert r.returncode == 0
    lines = r.stdout.strip().splitlines()
    assert len(lines) == 4 and "particle_spacing=0.006" in lines[0] and "--no-particles" in lines[0]
    assert "particle_spacing=0.004" in lines[1] and "--no-particles" not in lines[1]
    assert "--level 1" in lines[2] and "--level 2" in lines[3]
    (tmp_path / "full").mkdir()
    (tmp_path / "full" / "x").write_text("x")
    import campaign
    with pytest.raises(ValueError, match="not empty"):
        campaign.prepare_output(tmp_path / "full", overwrite=False)
    with pytest.raises(ValueError, match="repository"):
        campaign.prepare_output(COMPARE.parent, overwrite=True)


def test_runs_with_the_same_label_are_told_apart(tmp_path):
    import shutil
    from results_reader import read_run
    from report import distinct_labels
    a, b = tmp_path / "baseline", tmp_path / "with_delta"
    shutil.copytree(DATA / "sph_sample", a)
    shutil.copytree(DATA / "sph_sample", b)
    runs = distinct_labels([read_run(a), read_run(b)])
    assert runs[0].label != runs[1].label
    assert runs[0].label.endswith("(baseline)") and runs[1].label.endswith("(with_delta)")
