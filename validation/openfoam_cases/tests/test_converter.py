# SPDX-License-Identifier: BSD-3-Clause
"""foam_to_results turns stored function-object output into the layout's CSVs and run.json."""
import json
import shutil

import numpy as np
import pytest

import foam_readers
import foam_to_results
import measurements
from conftest import DATA

SAMPLE = DATA / "dam_break_obstacle_2d_sample"
EXPECTED = DATA / "dam_break_obstacle_2d_expected"
HEADERS = {
    "surge_front.csv": "time [s],x_front [m]",
    "pressure.csv": "time [s],P1 [Pa],P2 [Pa],P3 [Pa],P4 [Pa],P5 [Pa],P6 [Pa]",
    "force.csv": "time [s],Fx [N],Fy [N]",
    "gauges.csv": "time [s],H1 [m],H2 [m]",
}


@pytest.fixture
def converted(tmp_path):
    shutil.copytree(SAMPLE / "case", tmp_path / "case")
    run = foam_to_results.convert(tmp_path)
    return tmp_path, run


def test_csvs_match_expected(converted):
    out, _ = converted
    for name, header in HEADERS.items():
        got = (out / "measurements" / name).read_text()
        assert got.splitlines()[0] == header
        assert got == (EXPECTED / name).read_text(), name


def test_run_json(converted):
    out, run = converted
    assert json.loads((out / "run.json").read_text()) == run
    assert run["method"] == "vof" and run["engine"] == "interFoam"
    assert run["engine_version"] == "OpenFOAM v1912"
    assert run["scene"] == "dam_break_obstacle_2d" and run["level"] == 1
    assert run["cells"] == 2268 and run["steps"] == 5 and run["threads"] == 1
    assert run["resolution_m"] == pytest.approx(0.006)
    assert run["resolution_label"] == "level 1"
    assert sorted(run["measurements"]) == sorted("measurements/" + n for n in HEADERS)
    for key in ("particles", "particle_steps_per_s"):
        assert key not in run  # SPH only


def test_force_is_per_metre_of_span(converted):
    out, _ = converted
    raw = foam_readers.read_force(SAMPLE / "case" / "postProcessing" / "obstacleForce")
    csv = np.genfromtxt(out / "measurements" / "force.csv", delimiter=",", skip_header=1)
    assert np.allclose(csv[:, 1], raw[:, 1] / 0.0146, rtol=1e-8)
    assert np.all(csv[:, 1] > 170)  # the surge pushes the obstacle downstream


def test_pressures_are_the_probe_columns(converted):
    out, _ = converted
    pp = SAMPLE / "case" / "postProcessing"
    obst = foam_readers.read_time_series(pp / "sensorObstacle", "p")
    csv = np.genfromtxt(out / "measurements" / "pressure.csv", delimiter=",", skip_header=1)
    assert np.allclose(csv[:, 1:4], obst[:, 1:4])
    assert np.all(csv[:, 1] > 4000)  # impact on the obstacle
    assert foam_readers.read_probe_locations(pp / "sensorObstacle", "p")[0] == [0.292, 0.006, 0.0073]


def test_front_and_gauges_values(converted):
    out, _ = converted
    front = np.genfromtxt(out / "measurements" / "surge_front.csv", delimiter=",", skip_header=1)
    assert front[1, 1] == pytest.approx(0.2919)     # held at the obstacle face at 0.146 s
    assert front[2, 1] == pytest.approx(0.5839)     # water along the whole floor at 0.7 s
    gauges = np.genfromtxt(out / "measurements" / "gauges.csv", delimiter=",", skip_header=1)
    assert np.isnan(gauges[0, 2])                   # H2 (downstream) still dry at 0.1 s
    assert 0.05 < gauges[2, 2] < 0.15


def test_front_on_line_interpolates_the_crossing():
    x = np.array([0.0, 1.0, 2.0, 3.0])
    assert measurements.front_on_line(x, np.array([1, 1, 0.8, 0.2]), 0.5) == pytest.approx(2.5)
    assert measurements.front_on_line(x, np.array([1, 1, 1, 1.0]), 0.5) == 3.0
    assert np.isnan(measurements.front_on_line(x, np.zeros(4), 0.5))
    # a detached wet patch further on counts: largest x with alpha >= 0.5
    assert measurements.front_on_line(x, np.array([1, 0, 1, 0.0]), 0.5) == pytest.approx(2.5)


def test_gauge_height_is_the_alpha_integral():
    y = np.linspace(0.0, 1.0, 101)
    alpha = (y <= 0.3).astype(float)
    t, (h,) = measurements.gauge_height([(0.1, y[:, None], alpha), (0.2, y[:, None], 0 * y)], 0.5)
    assert h[0] == pytest.approx(0.3, abs=0.01)
    assert np.isnan(h[1])


def test_velocity_vectors_and_alpha_mask(tmp_path):
    """Vector probes `(ux uy uz)` are parsed; ux is nan where the probe is in air."""
    fo = DATA / "tall_column_3d_velocity_sample" / "velocityProbe"
    spec = {"function": "velocityProbe", "probe": 0, "isovalue": 0.5, "columns": ["ux"]}
    headers, t, (ux,) = foam_to_results.convert_velocity(fo.parent, spec, {})
    assert headers == ["ux [m/s]"]
    alpha = foam_readers.read_time_series(fo, "alpha.water")[:, 1]
    u = foam_readers.read_time_series(fo, "U")
    assert u.shape[1] == 4
    assert np.all(np.isnan(ux[alpha < 0.5]))
    assert np.all(ux[alpha >= 0.5] == u[alpha >= 0.5, 1])
    assert np.any(alpha >= 0.5) and np.any(alpha < 0.5)
