# SPDX-License-Identifier: BSD-3-Clause
"""compare/agreement.py: the differences it reports are the differences the runs have."""
import math

import numpy as np

import agreement
from conftest import write


def run(tmp_path, name, front, p1):
    t = np.arange(len(front)) * 1e-3
    write(tmp_path / name / "measurements" / "surge_front.csv",
          "time [s],x_front [m]\n" + "".join(f"{a!r},{b!r}\n" for a, b in zip(t, front)))
    write(tmp_path / name / "measurements" / "pressure.csv",
          "time [s],P1 [Pa],P4 [Pa]\n" + "".join(f"{a!r},{b!r},0.0\n" for a, b in zip(t, p1)))
    return tmp_path / name


def by_key(rows):
    return {(m, q, metric): v for m, q, metric, v, _ in rows}


def test_identical_runs_agree_exactly(tmp_path):
    pulse = np.exp(-((np.arange(400) - 200) / 20.0) ** 2) * 1e4
    a = run(tmp_path, "a", np.linspace(0.1, 0.3, 400), pulse)
    r = by_key(agreement.rows(a, a))
    assert r[("surge_front", "x_front", "max_abs")] == 0
    assert r[("pressure", "P1", "max_relative")] == 0
    assert r[("pressure", "P4", "max_relative")] == 0  # dry in both: no difference, not 0/0
    assert r[("pressure", "P1", "filtered_peak_relative")] == 0


def test_differences_are_measured(tmp_path):
    n = 400
    pulse = np.exp(-((np.arange(n) - 200) / 20.0) ** 2) * 1e4
    a = run(tmp_path, "a", np.linspace(0.1, 0.3, n), pulse)
    front = np.linspace(0.1, 0.3, n)
    front[123] += 0.002
    b = run(tmp_path, "b", front, 1.05 * pulse)
    r = by_key(agreement.rows(a, b))
    assert math.isclose(r[("surge_front", "x_front", "max_abs")], 0.002, rel_tol=1e-9)
    assert math.isclose(r[("surge_front", "x_front", "rms_abs")], 0.002 / math.sqrt(n), rel_tol=1e-9)
    assert math.isclose(r[("pressure", "P1", "max_relative")], 0.05, rel_tol=1e-9)
    assert math.isclose(r[("pressure", "P1", "filtered_peak_relative")], 0.05, rel_tol=1e-6)


def test_a_missing_measurement_is_reported(tmp_path):
    pulse = np.ones(50)
    a = run(tmp_path, "a", np.linspace(0.1, 0.3, 50), pulse)
    b = run(tmp_path, "b", np.linspace(0.1, 0.3, 50), pulse)
    (b / "measurements" / "pressure.csv").unlink()
    r = by_key(agreement.rows(a, b))
    assert ("pressure", "-", "missing") in r
