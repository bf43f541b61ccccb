# SPDX-License-Identifier: BSD-3-Clause
"""The report and campaign commands produce their files (on the stored samples; no solver runs)."""
import json
import shutil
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
        for s in list(e["sensors"].values()) + list(e["force"].values()):
            assert set(s) >= {"peak_time_s", "peak_rel_error_vof", "impulse_rel_error_vof", "filtered_peak_time_s",
                              "rise_time_s", "raw_to_filtered_ratio", "filtered_peak_rel_error_vof",
                              "filtered_peak_time_error_vof_s", "window_s", "window_from"}
        for s in e["sensors"].values():
            assert {"peak_pa", "filtered_peak_pa", "impulse_pa_s", "filtered_impulse_pa_s"} <= set(s)
        assert "pressure_filtered_peak_mean_abs_error_vof" in e
    sph, vof = m["runs"]
    assert vof["front_rms_error_vof_m"] == 0.0     # the reference against itself
    for name, s in sph["sensors"].items():         # one impulse window per sensor: the reference's
        if vof["sensors"][name]["window_s"] and s["window_s"]:
            assert s["window_s"] == vof["sensors"][name]["window_s"] and s["window_from"] == "VOF level 1"
    assert m["definitions"]["filter_cutoff_hz"] == 100 and m["definitions"]["filter_order"] == 4
    assert "dam_break_obstacle_2d_spectrum.png" in m["plots"]
    for png in ("front", "pressure", "force", "spectrum", "speed_vs_error", "snapshots"):
        assert (out / f"dam_break_obstacle_2d_{png}.png").stat().st_size > 1000
    text = (out / "report.md").read_text()
    assert "VOF fields missing" in text            # the sample case holds t = 0.1 s only
    assert "Reference: **VOF level 1**" in text
    assert "**Filter** (the default)" in text and "fc = 100 Hz" in text and "filtered peak [Pa]" in text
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


def test_a_run_that_stopped_early_is_drawn_apart_and_kept_off_the_pareto_front(tmp_path):
    def entry(label, wall, err, status="completed"):
        return {"label": label, "reference": "VOF level 2", "method": "sph", "wall_s": wall,
                "front_rms_error_lab_m": err, "status": status, "end_time_s": 0.5 if status != "completed" else 1.0}
    entries = [entry("a", 10.0, 0.03), entry("b", 40.0, 0.01), entry("stopped", 5.0, 0.001, "unstable")]
    done, stopped = plots.speed_error_points(entries, "front_rms_error_lab_m", 1.0)
    assert [p[2]["label"] for p in done] == ["a", "b"] and [p[2]["label"] for p in stopped] == ["stopped"]
    # faster and better than both, it would have been the whole front
    assert plots.pareto_front([(p[0], p[1]) for p in done]) == [0, 1]
    assert plots.speed_vs_error(entries, tmp_path / "s.png").stat().st_size > 1000


def test_filter_below_100_hz_is_refused_and_another_is_used(tmp_path):
    for cmd in (["report", str(DATA / "vof_sample")], ["campaign", "--dry-run"]):
        r = subprocess.run([sys.executable, str(COMPARE / cmd[0]), *cmd[1:], "--output", str(tmp_path / "o"),
                            "--filter-hz", "80"], capture_output=True, text=True)
        assert r.returncode != 0 and "at least 100 Hz" in r.stderr
        assert not (tmp_path / "o").exists()
    import report
    m = report.build([DATA / "vof_sample"], tmp_path / "o", filter_hz=250)
    assert m["definitions"]["filter_cutoff_hz"] == 250
    assert "set with --filter-hz" in (tmp_path / "o" / "report.md").read_text()


def fake_scenes(tmp_path, scene, variants=("modern",)):
    scenes = tmp_path / "scenes"
    scenes.mkdir()
    for name in (scene,) + tuple(f"{scene}_{v}" for v in variants):
        (scenes / f"{name}.toml").write_text("")
    return scenes


def test_campaign_presets_list_their_jobs(tmp_path):
    import campaign
    scenes = fake_scenes(tmp_path, "dam_break_obstacle_2d")
    expect = {"demo": ["sph_dx6mm", "sph_dx4mm", "sph_modern_dx6mm", "sph_modern_dx4mm", "vof_L1", "vof_L2"],
              "full": ["sph_dx8mm", "sph_dx6mm", "sph_dx4mm", "sph_dx2mm", "sph_modern_dx6mm", "sph_modern_dx4mm",
                       "sph_modern_dx3mm", "sph_modern_dx2mm", "vof_L1", "vof_L2", "vof_L4"],
              "modern_convergence": ["sph_modern_dx6mm", "sph_modern_dx4mm", "sph_modern_dx3mm", "sph_modern_dx2mm",
                                     "vof_L1", "vof_L2"],
              "modern_fine": ["sph_modern_dx3mm", "sph_modern_dx2mm", "sph_modern_dx1.5mm", "sph_modern_dx1mm",
                              "vof_L1", "vof_L2", "vof_L4"]}
    for preset, names in expect.items():
        todo = campaign.jobs(preset, "dam_break_obstacle_2d", tmp_path / "c", vof_parallel=2, scenes=scenes)
        assert [j.name for j in todo] == names
        for j in todo:
            cmd = " ".join(j.command)
            if j.name.startswith("sph"):
                toml = "dam_break_obstacle_2d_modern.toml" if "modern" in j.name else "dam_break_obstacle_2d.toml"
                assert str(scenes / toml) in cmd and str(tmp_path / "c" / "runs" / j.name) in cmd
                finest = {"demo": ("sph_dx4mm", "sph_modern_dx4mm"), "modern_fine": ("sph_modern_dx1mm",)}.get(
                    preset, ("sph_dx2mm", "sph_modern_dx2mm"))
                assert ("--no-particles" in cmd) != (j.name in finest)   # the finest run of each variant writes particles
                # only modern_fine sets the fast pair evaluation, and on every one of its SPH runs
                fast = "--set neighbours.pair_evaluation=once --set neighbours.search=verlet_lists"
                assert (fast in cmd) == (preset == "modern_fine")
            else:
                assert f"--level {j.name[-1]}" in cmd and ("--parallel 2" in cmd) == (j.name == "vof_L4")
    third = campaign.jobs("modern_convergence", "dam_break_obstacle_2d", tmp_path / "c", scenes=scenes)[2]
    assert "particle_spacing=0.003" in " ".join(third.command)


def test_campaign_refuses_a_missing_modern_scene(tmp_path, monkeypatch):
    import campaign
    scenes = fake_scenes(tmp_path, "wall_impact_2d", variants=())
    for preset in ("demo", "full", "modern_convergence", "modern_fine"):
        with pytest.raises(FileNotFoundError, match="wall_impact_2d_modern.toml"):
            campaign.jobs(preset, "wall_impact_2d", tmp_path / "c", scenes=scenes)
    monkeypatch.setattr(campaign, "SCENES", scenes)
    with pytest.raises(FileNotFoundError, match="wall_impact_2d_modern.toml"):
        campaign.run_campaign("demo", "wall_impact_2d", tmp_path / "c", dry_run=True, echo=lambda line: None)
    (scenes / "wall_impact_2d_modern.toml").write_text("")
    lines = []
    campaign.run_campaign("demo", "wall_impact_2d", tmp_path / "c", dry_run=True, echo=lines.append)
    assert len(lines) == 6 and "wall_impact_2d_modern.toml" in lines[2] and not (tmp_path / "c").exists()
    # the command says so too, naming the file
    r = subprocess.run([sys.executable, str(COMPARE / "campaign"), "--preset", "modern_convergence", "--scene",
                        "no_such_scene", "--output", str(tmp_path / "d"), "--dry-run"], capture_output=True, text=True)
    assert r.returncode == 1 and "no_such_scene_modern.toml" in r.stderr and "does not exist" in r.stderr


def test_output_refusals(tmp_path):
    import campaign
    (tmp_path / "full").mkdir()
    (tmp_path / "full" / "x").write_text("x")
    with pytest.raises(ValueError, match="not empty"):
        campaign.prepare_output(tmp_path / "full", overwrite=False)
    with pytest.raises(ValueError, match="repository"):
        campaign.prepare_output(COMPARE.parent, overwrite=True)


def test_a_modern_variant_joins_its_scene(tmp_path):
    import report
    modern = tmp_path / "sph_modern_dx4mm"
    shutil.copytree(DATA / "sph_sample", modern)
    info = json.loads((modern / "run.json").read_text())
    info["scene"] = "dam_break_obstacle_2d_modern"   # surge names a run after its scene file
    (modern / "run.json").write_text(json.dumps(info))
    m = report.build([DATA / "sph_sample", modern, DATA / "vof_sample"], tmp_path / "o")
    labels = [e["label"] for e in m["runs"]]
    assert labels == ["SPH dx = 4 mm", "SPH modern dx = 4 mm", "VOF level 1"]
    assert {e["scene"] for e in m["runs"]} == {"dam_break_obstacle_2d"} and m["runs"][1]["variant"] == "modern"
    assert all(e["reference"] == "VOF level 1" for e in m["runs"])
    assert "| SPH modern dx = 4 mm | P1 |" in (tmp_path / "o" / "report.md").read_text()


def test_a_run_that_stopped_early_is_marked_and_kept_out_of_time_to_accuracy(tmp_path):
    import report
    stopped = tmp_path / "sph_stopped"
    shutil.copytree(DATA / "sph_sample", stopped)
    info = json.loads((stopped / "run.json").read_text())
    info.update(status="unstable", end_time_s=0.867)
    (stopped / "run.json").write_text(json.dumps(info))
    m = report.build([stopped, DATA / "vof_sample"], tmp_path / "o")
    assert m["runs"][0]["status"] == "unstable" and m["runs"][1]["status"] == "completed"
    md = (tmp_path / "o" / "report.md").read_text()
    assert "| SPH dx = 4 mm (**unstable** at t = 0.867 s) |" in md
    assert "stopped before its end time" in md
    m = report.build([DATA / "sph_sample", DATA / "vof_sample"], tmp_path / "o2")
    assert "stopped before its end time" not in (tmp_path / "o2" / "report.md").read_text()


def test_runs_with_the_same_label_are_told_apart(tmp_path):
    from results_reader import read_run
    from report import distinct_labels
    a, b = tmp_path / "baseline", tmp_path / "with_delta"
    shutil.copytree(DATA / "sph_sample", a)
    shutil.copytree(DATA / "sph_sample", b)
    runs = distinct_labels([read_run(a), read_run(b)])
    assert runs[0].label != runs[1].label
    assert runs[0].label.endswith("(baseline)") and runs[1].label.endswith("(with_delta)")
