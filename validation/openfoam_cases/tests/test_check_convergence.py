# SPDX-License-Identifier: BSD-3-Clause
"""check_convergence.py on two made-up levels whose differences are known: arrival times,
peak differences (a ratio, or an absolute difference for a component near zero) and the first
wet reading of a velocity probe."""
import json

import numpy as np
import pytest

import check_convergence


def make_run(root, level, speed, fx_peak, ux_first, end=1.0):
    """A tall_column_3d-like run: front x = speed t, a force peak, a probe wet from t = 0.25 s."""
    d = root / ("L%d" % level)
    (d / "measurements").mkdir(parents=True)
    t = np.round(np.arange(0.0, end + 1e-9, 0.001), 6)
    (d / "run.json").write_text(json.dumps({
        "scene": "tall_column_3d", "level": level, "cells": 1000 * level, "steps": 10,
        "end_time_s": end, "wall_s": 1.0, "threads": 1, "resolution_m": 0.02 / level}))

    def write(name, header, cols):
        rows = ["%g,%s" % (ti, ",".join("%.9g" % c[k] for c in cols)) for k, ti in enumerate(t)]
        (d / "measurements" / name).write_text(header + "\n" + "\n".join(rows) + "\n")

    write("surge_front.csv", "time [s],x_front [m]", [np.minimum(speed * t, 1.59)])
    fx = fx_peak * np.exp(-((t - 0.3) / 0.02) ** 2)
    write("force.csv", "time [s],Fx [N],Fz [N]", [fx, 1e-3 * np.sin(40 * t)])
    ux = np.where(t >= 0.25, ux_first - (t - 0.25), np.nan)
    write("velocity.csv", "time [s],ux [m/s]", [ux])
    return d


def test_arrival_time_interpolates_between_samples():
    t = np.array([0.0, 0.1, 0.2])
    x = np.array([0.0, 0.5, 1.0])
    assert check_convergence.arrival_time(t, x, 0.75) == pytest.approx(0.15)
    assert np.isnan(check_convergence.arrival_time(t, x, 2.0))


def test_summary_reads_the_first_wet_probe_value(tmp_path):
    s = check_convergence.summarise(make_run(tmp_path, 1, 3.0, 20.0, 2.5))
    assert s["first_wet"]["ux [m/s]"] == pytest.approx((2.5, 0.25))
    assert s["peaks"]["Fx [N]"] == pytest.approx((20.0, 0.3))
    assert s["arrival"][0.6] == pytest.approx(0.2, abs=1e-6)


def test_level_differences(tmp_path, capsys):
    coarse = make_run(tmp_path, 1, 3.0, 22.0, 2.4)
    fine = make_run(tmp_path, 2, 4.0, 20.0, 2.0)
    check_convergence.main([str(fine), str(coarse)])   # any order: sorted by level
    out = capsys.readouterr().out
    block = out[out.index("level 1 vs level 2"):]
    diff = " ".join(block.split())   # the columns' padding does not matter
    assert "arrival at x = 0.600 m: dt = +0.0500 s" in diff     # 0.2 s against 0.15 s
    assert "peak Fx [N] +10.0 % (22.00 vs 20.00)" in diff
    assert "first wet ux [m/s] +20.0 % (2.40 vs 2.00), dt = +0.0000 s" in diff
    # Fz is 1e-3 N next to a 20 N Fx: reported as a difference, not a ratio
    line = next(l for l in block.splitlines() if l.strip().startswith("peak Fz [N]"))
    assert "%" not in line
