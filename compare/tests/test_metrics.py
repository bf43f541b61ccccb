# SPDX-License-Identifier: BSD-3-Clause
"""Metrics on synthetic runs with known answers: impact window, shared window, rise time, impulse,
relative and front errors."""
from math import erf
from pathlib import Path

import numpy as np
import pytest

import filters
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
    # the filter is linear and the same for both: the scaled, shifted pulse keeps its ratio and shift
    assert m["filtered_peak_rel_error_vof"] == pytest.approx(0.5, abs=2e-3)
    assert m["filtered_peak_time_error_vof_s"] == pytest.approx(0.01, abs=1e-4)
    # both integrate over the reference's window, which holds less of the later pulse's tail
    start, end = m["window_s"]
    assert m["window_s"] == metrics.sensor_metrics(ref, ref, "pressure")["P1"]["window_s"]
    part = lambda t0: erf((end - t0) / 0.005) - erf((start - t0) / 0.005)  # noqa: E731
    assert m["impulse_rel_error_vof"] == pytest.approx(1.5 * part(0.11) / part(0.1) - 1, abs=2e-3)


def ringing(t, seed, amplitude=800.0):
    """SPH-like acoustic noise: a few random-phase modes between 200 and 1000 Hz."""
    rng = np.random.default_rng(seed)
    f, phase = rng.uniform(200, 1000, 6), rng.uniform(0, 2 * np.pi, 6)
    return amplitude * np.sum(np.sin(2 * np.pi * f[:, None] * t + phase[:, None]), axis=0), f, phase


def test_shared_window_is_the_references_for_runs_with_different_noise():
    t_ref = np.arange(0, 0.3, 2e-4)
    ref = make_run("vof", t_ref, pressure={"P1": pulse(t_ref)})
    own_ref = metrics.pulse_metrics(t_ref, pulse(t_ref))
    rng = np.random.default_rng(3)
    for seed, scale, t0 in ((1, 1.2, 0.104), (2, 0.8, 0.097)):
        t = np.cumsum(rng.uniform(1e-5, 5e-5, 9000))   # non-uniform steps, like SPH
        noise, f, phase = ringing(t, seed)
        run = make_run("sph", t, pressure={"P1": scale * pulse(t, t0=t0) + noise})
        m = metrics.sensor_metrics(run, ref, "pressure")["P1"]
        assert m["window_s"] == own_ref["window_s"] and m["window_from"] == ref.label
        start, end = m["window_s"]
        # exact integral of the run's own (raw) series over that window: pulse by erf, modes by cos
        w = 2 * np.pi * f
        expect = scale * 1000 * 0.005 * np.sqrt(np.pi) / 2 * (erf((end - t0) / 0.005) - erf((start - t0) / 0.005)) \
            + 800 * np.sum((np.cos(w * start + phase) - np.cos(w * end + phase)) / w)
        assert m["impulse"] == pytest.approx(expect, rel=2e-3)
        assert m["raw_to_filtered_ratio"] > 1.5   # the ringing lifts the raw peak, the filter removes it
        assert m["filtered_peak_rel_error_vof"] == pytest.approx(scale - 1, abs=0.03)


def test_without_reference_each_run_uses_its_own_filtered_window():
    t = np.arange(0, 0.3, 1e-4)
    run = make_run("sph", t, pressure={"P1": pulse(t, t0=0.15)})
    m = metrics.sensor_metrics(run, None, "pressure")["P1"]
    tf, yf = filters.lowpass(t, pulse(t, t0=0.15))
    own = metrics.impact(tf, yf)
    assert m["window_from"] == "own" and m["window_s"] == [own["window_start_s"], own["window_end_s"]]
    assert m["window_s"][1] == pytest.approx(own["peak_time_s"] + metrics.IMPACT_AFTER_S)
    assert m["peak_rel_error_vof"] is None and m["impulse_rel_error_vof"] is None


def test_rise_time_of_a_linear_ramp():
    t = np.linspace(0, 0.4, 575)         # the peak (0.2 s) on a sample, the crossings between samples
    ramp = 1000 * np.interp(t, [0.0, 0.1, 0.2, 0.25, 0.4], [0, 0, 1, 0, 0])
    assert metrics.rise_time(t, ramp) == pytest.approx(0.8 * 0.1, abs=1e-9)
    # through the filter: a 100 ms ramp is far slower than 100 Hz, its 10-90 % rise stays 80 ms
    t = np.arange(0, 1.0, 2e-5)
    slow = 1000 * np.interp(t, [0.0, 0.3, 0.4], [0, 0, 1]) * np.exp(-np.clip(t - 0.4, 0, None) / 0.2)
    assert metrics.pulse_metrics(t, slow)["rise_time_s"] == pytest.approx(0.08, abs=1e-3)


def test_mean_filtered_peak_error_over_p1_to_p3():
    sensors = {"P1": {"filtered_peak_rel_error_vof": -0.2}, "P2": {"filtered_peak_rel_error_vof": 0.4},
               "P3": {"filtered_peak_rel_error_vof": None}, "P4": {"filtered_peak_rel_error_vof": 5.0}}
    assert metrics.mean_abs_filtered_peak_error(sensors) == pytest.approx(0.3)
    assert metrics.mean_abs_filtered_peak_error({"P4": {"filtered_peak_rel_error_vof": 1.0}}) is None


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
