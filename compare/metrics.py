# SPDX-License-Identifier: BSD-3-Clause
"""Metrics of one run: surge-front errors (lab, reference VOF), impact pressures, cost.

Definitions (also in README.md):
- front_rms_error_lab_m: RMS [m] of x_run(t_lab - s) - x_lab over the lab record's comparison
  window, s fitted once (align.fit_time_shift) when the record's time origin is uncertain.
- front_rms_error_vof_m: RMS [m] of x_run - x_ref on a common uniform time base (the overlap of the
  two runs, the coarser sampling step), no shift (t = 0 is the release in both); the _free_run_m
  variant only until the reference front first comes within 2 mm of the first obstacle.
- impact (pressure sensors and Fx): raw peak [Pa] = the largest sample (nan counted as 0, the dry
  value) and its time; the series filtered by filters.lowpass (zero-phase, the same for every run):
  filtered peak and its time, rise time = from where the filtered series last rose through 10 % of
  its peak before the peak to where it first reached 90 % (crossings interpolated), raw/filtered
  peak ratio. Impulse window: on the reference's filtered series, from where it last rose through
  10 % of its filtered peak before that peak to 20 ms after it; every run of the scene integrates
  its raw series (and its filtered one) over that one window. Without a reference each run uses the
  window of its own filtered series.
- relative errors: (run - ref) / |ref|, ref = the finest VOF level of the scene; peak time errors
  t_peak - t_peak,ref (raw and filtered).
"""
import numpy as np

import align
import filters

IMPACT_THRESHOLD = 0.10   # window starts where p last rose above this fraction of the peak [-]
IMPACT_AFTER_S = 0.020    # window ends this long after the peak [s]
RISE_LOW, RISE_HIGH = 0.10, 0.90   # rise time between these fractions of the filtered peak [-]
# The mean pressure error of the speed plot: the obstacle's sensors only (P4-P6 on the dam break's
# right wall see VOF's entrapped air pocket, which single-phase SPH cannot have).
SUMMARY_SENSORS = ("P1", "P2", "P3")
# Force metrics for the streamwise component only: the vertical force on a floor-mounted body is
# near zero in the reference, so its relative errors would be meaningless (it is still plotted).
FORCE_COMPONENTS = ("Fx",)
FREE_RUN_TOLERANCE_M = 0.002  # the free run ends when the reference front is this close to x_max [m]


def _trapezoid(y, x):
    return float(np.trapezoid(y, x)) if hasattr(np, "trapezoid") else float(np.trapz(y, x))


def _last_below(y, k, level):
    """Index of the last sample before k below level (None if there is none)."""
    below = np.nonzero(y[:k] < level)[0]
    return int(below[-1]) if below.size else None


def _crossing(t, y, i, level):
    """Time where y crosses level between samples i and i + 1 (linear)."""
    return float(t[i] + (level - y[i]) / (y[i + 1] - y[i]) * (t[i + 1] - t[i]))


def rise_crossing(t, y, k, level):
    """Time [s] at which y last rose through `level` before index k (interpolated; t[0] if never below)."""
    i = _last_below(y, k, level)
    return float(t[0]) if i is None else _crossing(t, y, i, level)


def rise_time(t, y, low=RISE_LOW, high=RISE_HIGH):
    """From where y last rose through low * peak before its peak to where it first reached high * peak
    after that [s]. Crossings interpolated linearly; None when the series has no positive peak."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    if y.size == 0 or not np.max(y) > 0:
        return None
    k = int(np.argmax(y))
    i = _last_below(y, k, low * y[k])
    t_low = float(t[0]) if i is None else _crossing(t, y, i, low * y[k])
    start = 0 if i is None else i + 1
    j = start + int(np.argmax(y[start:k + 1] >= high * y[k]))   # y[j - 1] < high * peak <= y[j]
    t_high = float(t[j]) if j == 0 else _crossing(t, y, j - 1, high * y[k])
    return t_high - t_low


def integral(t, y, window):
    """Trapezoid integral of y over window = (start, end) [s] clipped to the record, ends interpolated;
    None when the window misses the record."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    start, end = max(window[0], t[0]), min(window[1], t[-1])
    if not end > start:
        return None
    inner = (t > start) & (t < end)
    tw = np.concatenate(([start], t[inner], [end]))
    return _trapezoid(np.interp(tw, t, y), tw)


def impact(t, p, threshold=IMPACT_THRESHOLD, after_s=IMPACT_AFTER_S):
    """Peak, time of peak, impact window and impulse of one series (used on the filtered one).

    t [s], p [Pa] (or [N]); nan samples are ignored. Window: from where p last rose through
    threshold * peak before the peak (interpolated) to after_s after the peak (at most the record's
    end). Returns a dict with peak, peak_time_s, window_start_s, window_end_s, impulse (integral
    over the window, [Pa s] or [N s]); None when the series has no finite positive value.
    """
    t, p = np.asarray(t, float), np.asarray(p, float)
    ok = np.isfinite(p)
    t, p = t[ok], p[ok]
    if p.size == 0 or not np.max(p) > 0:
        return None
    k = int(np.argmax(p))
    peak, t_peak = float(p[k]), float(t[k])
    window = (rise_crossing(t, p, k, threshold * peak), min(t_peak + after_s, float(t[-1])))
    return {"peak": peak, "peak_time_s": t_peak, "window_start_s": window[0],
            "window_end_s": window[1], "impulse": integral(t, p, window)}


def pulse_metrics(t, y, cutoff_hz=filters.CUTOFF_HZ, order=filters.ORDER, window=None):
    """Raw and filtered impact of one pressure (or force) series; nan counts as 0 (dry).

    window: (start, end) [s] to integrate over (the reference's), or None for the series' own
    (impact() of its filtered series). Returns peak, peak_time_s, filtered_peak,
    filtered_peak_time_s, rise_time_s (filtered), raw_to_filtered_ratio, window_s (clipped to the
    record), impulse (raw), filtered_impulse; None when neither series has a positive peak.
    """
    t = np.asarray(t, float)
    y = np.where(np.isfinite(np.asarray(y, float)), y, 0.0)
    if y.size == 0 or not np.max(y) > 0:
        return None
    tu, yf = filters.lowpass(t, y, cutoff_hz, order)
    own = impact(tu, yf)
    if own is None:
        return None
    k = int(np.argmax(y))
    if window is None:
        window = (own["window_start_s"], own["window_end_s"])
    window = (max(window[0], float(t[0])), min(window[1], float(t[-1])))
    return {"peak": float(y[k]), "peak_time_s": float(t[k]), "filtered_peak": own["peak"],
            "filtered_peak_time_s": own["peak_time_s"], "rise_time_s": rise_time(tu, yf),
            "raw_to_filtered_ratio": float(y[k]) / own["peak"],
            "window_s": list(window) if window[1] > window[0] else None,
            "impulse": integral(t, y, window), "filtered_impulse": integral(tu, yf, window)}


def relative(value, ref):
    """(value - ref) / |ref|, None when either is missing or ref is 0."""
    if value is None or ref is None or not np.isfinite(ref) or ref == 0:
        return None
    return float((value - ref) / abs(ref))


def lab_error(run, record):
    """Error of a run against one lab record (see the module docstring); None if not measured."""
    series = run.measurements.get(record.measurement)
    if series is None or record.quantity not in series.columns:
        return None
    t_ref, y_ref = record.time[record.selected], record.value[record.selected]
    t_run, y_run = series.time, series[record.quantity]
    shift, at_bound = 0.0, False
    if record.time_origin_uncertain:
        shift, _, at_bound = align.fit_time_shift(t_run, y_run, t_ref, y_ref, record.max_shift_s)
    err = align.shifted_error(t_run, y_run, t_ref, y_ref, shift)
    out = {"record": record.name, "window": record.window, "shift_s": shift,
           "shift_at_bound": bool(at_bound), "rms": align.rms(err),
           "max_abs": float(np.nanmax(np.abs(err))) if np.any(np.isfinite(err)) else None,
           "points": int(np.sum(np.isfinite(err)))}
    if "T_per_s" in record.scales:
        out["shift_T"] = shift * record.scales["T_per_s"]
    if record.scales.get("peak"):
        # Peak of the run over the lab window, on the lab clock (t_run + shift), against the lab's.
        in_window = (t_run + shift >= t_ref.min()) & (t_run + shift <= t_ref.max()) & np.isfinite(y_run)
        if np.any(in_window):
            k = np.argmax(np.where(in_window, y_run, -np.inf))
            out["run_peak"], out["run_peak_time_s"] = float(y_run[k]), float(t_run[k] + shift)
        k = int(np.argmax(y_ref))
        out["lab_peak"], out["lab_peak_time_s"] = float(y_ref[k]), float(t_ref[k])
        if "run_peak" in out:
            out["peak_rel_error_lab"] = (out["run_peak"] - out["lab_peak"]) / abs(out["lab_peak"])
    return out


def series_rms_difference(run, ref, measurement, quantity, x_max=None):
    """RMS [unit] of run - ref on a common time base (no shift); x_max: only while ref < x_max."""
    a, b = run.measurements.get(measurement), ref.measurements.get(measurement)
    if a is None or b is None or quantity not in a.columns or quantity not in b.columns:
        return None
    t = align.common_time_base(a.time, b.time)
    ya, yb = align.resample(a.time, a[quantity], t), align.resample(b.time, b[quantity], t)
    keep = np.ones(t.shape, bool)
    if x_max is not None:
        # the free run: until the reference front first reaches x_max (later the front can fall
        # back below x_max, e.g. a dry patch behind the obstacle, which is not the free run)
        # (within FREE_RUN_TOLERANCE_M: VOF's sample lines stop 0.1 mm short of a wall)
        reached = np.nonzero(yb >= x_max - FREE_RUN_TOLERANCE_M)[0]
        keep = t < (t[reached[0]] if reached.size else np.inf)
    value = align.rms((ya - yb)[keep])
    return value if np.isfinite(value) else None


def sensor_metrics(run, ref, measurement, cutoff_hz=filters.CUTOFF_HZ, order=filters.ORDER):
    """Per column of a measurement (pressure sensors, force components): raw and filtered impact,
    impulse over the reference's window (own window without a reference), errors vs ref."""
    series = run.measurements.get(measurement)
    if series is None:
        return {}
    ref_series = ref.measurements.get(measurement) if ref is not None else None
    out = {}
    for name, values in series.columns.items():
        theirs = pulse_metrics(ref_series.time, ref_series[name], cutoff_hz, order) \
            if ref_series is not None and name in ref_series.columns else None
        window = theirs["window_s"] if theirs else None
        mine = theirs if run is ref else pulse_metrics(series.time, values, cutoff_hz, order, window)
        get = (lambda d, k: d[k] if d else None)
        out[name] = {"unit": series.units[name]}
        for key in ("peak", "peak_time_s", "filtered_peak", "filtered_peak_time_s", "rise_time_s",
                    "raw_to_filtered_ratio", "window_s", "impulse", "filtered_impulse"):
            out[name][key] = get(mine, key)
        out[name]["window_from"] = ref.label if window else "own"
        for key in ("peak", "filtered_peak", "impulse", "filtered_impulse"):
            out[name][f"{key}_rel_error_vof"] = relative(get(mine, key), get(theirs, key))
        for key, error in (("peak_time_s", "peak_time_error_vof_s"),
                           ("filtered_peak_time_s", "filtered_peak_time_error_vof_s")):
            out[name][error] = (mine[key] - theirs[key]) if mine and theirs else None
    return out


def mean_abs_filtered_peak_error(sensors, names=SUMMARY_SENSORS):
    """Mean |filtered_peak_rel_error_vof| over the named sensors that have one (None if none does)."""
    errors = [abs(sensors[n]["filtered_peak_rel_error_vof"]) for n in names
              if n in sensors and sensors[n].get("filtered_peak_rel_error_vof") is not None]
    return float(np.mean(errors)) if errors else None


def run_metrics(run, ref, lab_records, front_x_max=None, cutoff_hz=filters.CUTOFF_HZ, order=filters.ORDER):
    """The metrics.json entry of one run (ref: the scene's finest VOF run, or None)."""
    labs = [e for e in (lab_error(run, r) for r in lab_records) if e is not None]
    front_lab = next((e for e in labs if e["record"].startswith("Martin & Moyce")), None)
    sensors = {k: _pressure_keys(v) for k, v in sensor_metrics(run, ref, "pressure", cutoff_hz, order).items()}
    entry = {
        "path": str(run.path), "method": run.method, "scene": run.scene, "variant": run.variant,
        "label": run.label, "resolution": run.info.get("resolution_label"),
        "resolution_m": run.resolution_m, "particles": run.info.get("particles"),
        "cells": run.info.get("cells"), "wall_s": run.wall_s, "threads": run.info.get("threads"),
        "status": run.status, "end_time_s": run.info.get("end_time_s"),
        "reference": ref.label if ref is not None else None,
        "front_rms_error_lab_m": front_lab["rms"] if front_lab else None,
        "front_lab_shift_s": front_lab["shift_s"] if front_lab else None,
        "front_lab_shift_T": front_lab.get("shift_T") if front_lab else None,
        "front_rms_error_vof_m": series_rms_difference(run, ref, "surge_front", "x_front") if ref else None,
        "front_rms_error_vof_free_run_m": series_rms_difference(run, ref, "surge_front", "x_front",
                                                                front_x_max) if ref and front_x_max else None,
        "lab": labs,
        "sensors": sensors,
        "pressure_filtered_peak_mean_abs_error_vof": mean_abs_filtered_peak_error(sensors),
        "force": {k: v for k, v in sensor_metrics(run, ref, "force", cutoff_hz, order).items()
                  if k in FORCE_COMPONENTS},
    }
    return entry


def _pressure_keys(m):
    """Pressure sensors carry the issue's key names ([Pa] in peak_pa, [Pa s] in impulse_pa_s)."""
    rename = {"peak": "peak_pa", "filtered_peak": "filtered_peak_pa", "impulse": "impulse_pa_s",
              "filtered_impulse": "filtered_impulse_pa_s"}
    return {rename.get(k, k): v for k, v in m.items() if k != "unit"}
