# SPDX-License-Identifier: BSD-3-Clause
"""Both readers on the stored samples (SPH and VOF folders), the lab data and the layout checks."""
import numpy as np
import pytest

import foam_fields
import lab_data
import particles
from conftest import DATA
from results_reader import read_measurement, read_run


@pytest.mark.parametrize("name,method,size_key", [("sph_sample", "sph", "particles"), ("vof_sample", "vof", "cells")])
def test_read_run_samples(name, method, size_key):
    run = read_run(DATA / name)
    assert run.method == method and run.scene == "dam_break_obstacle_2d"
    assert run.size == run.info[size_key] and run.wall_s > 0
    p = run.measurements["pressure"]
    assert list(p.columns) == ["P1", "P2", "P3", "P4", "P5", "P6"] and p.units["P1"] == "Pa"
    f = run.measurements["surge_front"]
    assert f.units["x_front"] == "m" and np.all(np.diff(f.time) > 0)
    assert 0.1 < np.nanmax(f["x_front"]) <= 0.584 + 0.004  # SPH: + dx/2 past the wall


def test_vof_sample_has_nan_gauges():
    g = read_run(DATA / "vof_sample").measurements["gauges"]
    assert np.isnan(g["H2"][0])   # dry at the start: nan in the layout


def test_bad_header_and_missing_run_json(tmp_path):
    (tmp_path / "bad.csv").write_text("t,x\n0,1\n")
    with pytest.raises(ValueError, match="bad.csv"):
        read_measurement(tmp_path / "bad.csv")
    (tmp_path / "ok.csv").write_text("time [s],x_front [m]\n")
    assert read_measurement(tmp_path / "ok.csv").time.size == 0
    with pytest.raises(FileNotFoundError, match="run.json"):
        read_run(tmp_path)


def test_particles_sample():
    run = read_run(DATA / "sph_sample")
    files = run.particle_files()
    snap = particles.read_particles(files[0])
    assert snap["points"].shape[1] == 3 and len(snap["pressure"]) == len(snap["kind"])
    assert (snap["kind"] == particles.WALL_KIND).any() and (snap["kind"] == 0).any()
    f, t = particles.nearest_snapshot(files, 0.19)
    assert f == files[0] and t == pytest.approx(snap["time"])


def test_foam_case_sample():
    case = read_run(DATA / "vof_sample").vof_case()
    assert foam_fields.field_times(case) == [0.1]
    centres, alpha = foam_fields.read_field_at(case, 0.1)
    assert centres.shape == (12, 3)
    assert centres[:, 0].min() == pytest.approx(0.05) and centres[:, 1].max() == pytest.approx(0.25)
    assert np.all(alpha[centres[:, 0] < 0.2] == 1) and np.all(alpha[centres[:, 0] > 0.2] == 0)
    assert foam_fields.read_field_at(case, 0.2) is None


def test_martin_moyce_scaling():
    rec = lab_data.martin_moyce_front(a=0.1461, x_max=0.292)
    rate = np.sqrt(2 * 9.81 / 0.1461)
    assert rec.value[0] == pytest.approx(1.11 * 0.1461) and rec.time[0] == pytest.approx(0.41 / rate)
    assert rec.time_origin_uncertain and rec.max_shift_s == pytest.approx(0.5 / rate)
    assert lab_data.records_for("no_such_scene") == []


def test_yeh_petroff_and_koshizuka_oka_records():
    force, velocity = lab_data.records_for("tall_column_3d")
    assert (force.measurement, force.quantity, force.time.size) == ("force", "Fx", 329)
    assert np.all(np.diff(force.time) >= 0)  # digitised points sorted by time
    assert force.value.max() == pytest.approx(33.1, abs=0.1)  # the README's maximum, 33.1 N at 0.396 s
    assert (velocity.measurement, velocity.quantity, velocity.time.size) == ("velocity", "ux", 144)
    ko = lab_data.records_for("wall_impact_2d")[1]
    # DualSPHysics' copy is scaled to L = 1 m; at L = 0.4 m its first point T = 0.408, Z = 1.128.
    assert ko.scales["a"] == 0.4
    assert ko.time[0] * ko.scales["T_per_s"] == pytest.approx(0.408, abs=0.002)
    assert ko.value[0] / 0.4 == pytest.approx(1.128)
