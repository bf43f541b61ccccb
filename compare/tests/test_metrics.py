# SPDX-License-Identifier: BSD-3-Clause
"""Metrics on synthetic runs with known answers: impact window, impulse, relative and front errors."""
from pathlib import Path

import numpy as np
import pytest

import lab_data
import metrics
from results_reader import Run, Series


def pulse(t, t0=0.1, peak=1000.0, width=0.005):
    return peak * np.exp(-((t - t0) / width) ** 2)


def make_run(method, t, **columns_by_measurement):
    meas = {name: Series(name, t, dict(cols), {k: ("m" if name == "surge_front" else "Pa") for k in cols})
            for name, cols in columns_by_measurement.items()}
    return Run(Path(method), {"method": method, "scene": "synthetic", "resolution_label": method}, meas)


def test_impact_peak_window_impulse_of_gaussian():
    t = np.arange(0, 0.3, 1e-5)
    m = metrics.impact(t, pulse(t))
    assert m["peak"] == pytest.approx(1000.0) and m["peak_time_s"] == pytest.approx(0.1, abs=1e-5)
    # exp(-u^2) = 0.1 at u = sqrt(ln 10): the window starts there and ends 20 ms after the peak
    assert m["window_start_s"] == pytest.approx(0.1 - 0.005 * np.sqrt(np.log(10)), abs=2e-5)
    assert m["window_end_s"] == pytest.approx(0.12)
    # the whole pulse's integral is peak * width * sqrt(pi); the window misses the tail before it
    from math import erf, sqrt, pi
    expect = 1000 * 0.005 * sqrt(pi) / 2 * (1 + erf(sqrt(np.log(10))))
    assert m["impulse"] == pytest.approx(expect, rel=1e-3)


def test_impact_scaled_and_sampling_independent():
    fine, coarse = np.arange(0, 0.3, 1e-5), np.arange(0, 0.3, 2e-4)
    a, b = metrics.impact(fine, pulse(fine)), metrics.impact(coarse, 2 * pulse(coarse))
    assert metrics.relative(b["peak"], a["peak"]) == pytest.approx(1.0, abs=1e-3)
    assert metrics.relative(b["impulse"], a["impulse"]) == pytest.approx(1.0, abs=5e-3)


def test_impact_ignores_nan_and_earlier_bump():
    t = np.arange(0, 0.3, 1e-4)
    p = pulse(t) + pulse(t, t0=0.03, peak=300)  # an earlier bump above 10 % must not open the window
    p[:50] = np.nan
    m = metrics.impact(t, p)
    assert 0.05 < m["window_start_s"] < 0.1
    assert metrics.impact(t, np.full(t.shape, np.nan)) is None


def test_relative_error_none_for_missing_or_zero_ref():
    assert metrics.relative(1.1, 1.0) == pytest.approx(0.1)
    assert metrics.relative(1.0, 0.0) is None and metrics.relative(None, 1.0) is None


def test_sensor_metrics_against_reference_shifted_scaled():
    t_ref, t_run = np.arange(0, 0.3, 1e-4), np.arange(0, 0.3, 3e-5)
    ref = make_run("vof", t_ref, pressure={"P1": pulse(t_ref)})
    run = make_run("sph", t_run, pressure={"P1": 1.5 * pulse(t_run, t0=0.11)})
    m = metrics.sensor_metrics(run, ref, "pressure")["P1"]
    assert m["peak_rel_error_vof"] == pytest.approx(0.5, abs=1e-3)
    assert m["peak_time_error_vof_s"] == pytest.approx(0.01, abs=1e-4)
    assert m["impulse_rel_error_vof"] == pytest.approx(0.5, abs=5e-3)


def test_front_error_vs_reference_constant_offset_and_free_run():
    t_ref, t_run = np.arange(0, 1, 1e-3), np.arange(0, 1, 7e-5)
    x = lambda t: np.minimum(0.15 + t, 0.5)  # noqa: E731
    ref = make_run("vof", t_ref, surge_front={"x_front": x(t_ref)})
    run = make_run("sph", t_run, surge_front={"x_front": x(t_run) + 0.003})
    assert metrics.series_rms_difference(run, ref, "surge_front", "x_front") == pytest.approx(0.003, rel=1e-6)
    # free run: only until the reference reaches 0.3 m; after that the run is 0.1 m off
    run2 = make_run("sph", t_run, surge_front={"x_front": np.where(t_run < 0.16, x(t_run), 0.0)})
    assert metrics.series_rms_difference(run2, ref, "surge_front", "x_front", x_max=0.3) == pytest.approx(0.0, abs=1e-9)


def test_lab_error_recovers_shift_of_martin_moyce():
    rec = lab_data.martin_moyce_front(a=0.1461, x_max=0.292)
    assert rec.selected.sum() == 3   # Z = 1.44, 1.67, 1.89 (the VOF README's points)
    # a run whose front passes exactly through the lab points, 25 ms before the lab clock says
    t_run = np.arange(0, 0.5, 1e-4)
    x_run = np.interp(t_run + 0.025, rec.time, rec.value)
    run = make_run("sph", t_run, surge_front={"x_front": x_run})
    e = metrics.lab_error(run, rec)
    assert e["shift_s"] == pytest.approx(0.025, abs=1e-4)
    assert e["shift_T"] == pytest.approx(0.025 * np.sqrt(2 * 9.81 / 0.1461), abs=2e-3)
    assert e["rms"] < 1e-5 and e["points"] == 3


def test_lab_error_peak_and_shift_of_a_force_record():
    """A run whose force is the lab record delayed by 50 ms and scaled by 1.2: the fit recovers the
    shift, and the peak is compared on the lab clock."""
    lab_t = np.linspace(0.0, 1.5, 301)
    lab_F = 30.0 * np.exp(-((lab_t - 0.4) / 0.05) ** 2) + 15.0 * (lab_t > 0.4)
    record = lab_data.LabRecord(name="synthetic force", measurement="force", quantity="Fx", unit="N", time=lab_t,
                                value=lab_F, selected=np.ones(lab_t.shape, bool), time_origin_uncertain=True,
                                max_shift_s=0.2, scales={"peak": True})
    t = np.arange(0.0, 1.6, 1e-3)
    F = 1.2 * np.interp(t - 0.05, lab_t, lab_F, left=0.0)
    run = make_run("sph", t, force={"Fx": F})
    e = metrics.lab_error(run, record)
    assert e["shift_s"] == pytest.approx(-0.05, abs=2e-3)
    assert e["lab_peak"] == pytest.approx(lab_F.max()) and e["lab_peak_time_s"] == pytest.approx(0.4, abs=0.006)
    assert e["run_peak_time_s"] == pytest.approx(0.4, abs=0.006)
    assert e["peak_rel_error_lab"] == pytest.approx(0.2, abs=0.01)
