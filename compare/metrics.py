# SPDX-License-Identifier: BSD-3-Clause
"""Metrics of one run: surge-front errors (lab, reference VOF), impact pressures, cost.

Definitions (also in README.md):
- front_rms_error_lab_m: RMS [m] of x_run(t_lab - s) - x_lab over the lab record's comparison
  window, s fitted once (align.fit_time_shift) when the record's time origin is uncertain.
- front_rms_error_vof_m: RMS [m] of x_run - x_ref on a common uniform time base (the overlap of the
  two runs, the coarser sampling step), no shift (t = 0 is the release in both); the _free_run_m
  variant only until the reference front first comes within 2 mm of the first obstacle.
- impact: peak [Pa] = the largest sample, its time [s]; impact window = from the last time before
  the peak at which p was below 10 % of the peak (start of the excursion holding the peak) to 20 ms
  after the peak; impulse [Pa s] = integral of p over that window (each run its own window).
- relative errors: (run - ref) / |ref|, ref = the finest VOF level of the scene.
"""
import numpy as np

import align

IMPACT_THRESHOLD = 0.10   # window starts where p last rose above this fraction of the peak [-]
IMPACT_AFTER_S = 0.020    # window ends this long after the peak [s]
# Force metrics for the streamwise component only: the vertical force on a floor-mounted body is
# near zero in the reference, so its relative errors would be meaningless (it is still plotted).
FORCE_COMPONENTS = ("Fx",)
FREE_RUN_TOLERANCE_M = 0.002  # the free run ends when the reference front is this close to x_max [m]


def _trapezoid(y, x):
    return float(np.trapezoid(y, x)) if hasattr(np, "trapezoid") else float(np.trapz(y, x))


def impact(t, p, threshold=IMPACT_THRESHOLD, after_s=IMPACT_AFTER_S):
    """Peak, time of peak, impact window and impulse of one pressure (or force) series.

    t [s], p [Pa] (or [N]); nan samples are ignored (a dry sensor). Returns a dict with peak,
    peak_time_s, window_start_s, window_end_s, impulse (integral over the window, [Pa s] or [N s]);
    None when the series has no finite positive value.
    """
    t, p = np.asarray(t, float), np.asarray(p, float)
    ok = np.isfinite(p)
    t, p = t[ok], p[ok]
    if p.size == 0 or not np.max(p) > 0:
        return None
    k = int(np.argmax(p))
    peak, t_peak = float(p[k]), float(t[k])
    below = np.nonzero(p[:k] < threshold * peak)[0]
    t_start = float(t[below[-1]]) if below.size else float(t[0])
    t_end = min(t_peak + after_s, float(t[-1]))
    inner = (t > t_start) & (t < t_end)
    tw = np.concatenate(([t_start], t[inner], [t_end]))
    pw = np.interp(tw, t, p)  # window ends fall between samples: interpolate them
    return {"peak": peak, "peak_time_s": t_peak, "window_start_s": t_start,
            "window_end_s": t_end, "impulse": _trapezoid(pw, tw)}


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


def sensor_metrics(run, ref, measurement):
    """Per column of a measurement (pressure sensors, force components): impact and errors vs ref."""
    series = run.measurements.get(measurement)
    if series is None:
        return {}
    ref_series = ref.measurements.get(measurement) if ref is not None else None
    out = {}
    for name, values in series.columns.items():
        mine = impact(series.time, values)
        theirs = impact(ref_series.time, ref_series[name]) \
            if ref_series is not None and name in ref_series.columns else None
        get = (lambda d, k: d[k] if d else None)
        out[name] = {
            "unit": series.units[name],
            "peak": get(mine, "peak"), "peak_time_s": get(mine, "peak_time_s"),
            "window_s": [mine["window_start_s"], mine["window_end_s"]] if mine else None,
            "impulse": get(mine, "impulse"),
            "peak_rel_error_vof": relative(get(mine, "peak"), get(theirs, "peak")),
            "peak_time_error_vof_s": (mine["peak_time_s"] - theirs["peak_time_s"]) if mine and theirs else None,
            "impulse_rel_error_vof": relative(get(mine, "impulse"), get(theirs, "impulse")),
        }
    return out


def run_metrics(run, ref, lab_records, front_x_max=None):
    """The metrics.json entry of one run (ref: the scene's finest VOF run, or None)."""
    labs = [e for e in (lab_error(run, r) for r in lab_records) if e is not None]
    front_lab = next((e for e in labs if e["record"].startswith("Martin & Moyce")), None)
    entry = {
        "path": str(run.path), "method": run.method, "scene": run.scene,
        "label": run.label, "resolution": run.info.get("resolution_label"),
        "resolution_m": run.resolution_m, "particles": run.info.get("particles"),
        "cells": run.info.get("cells"), "wall_s": run.wall_s, "threads": run.info.get("threads"),
        "reference": ref.label if ref is not None else None,
        "front_rms_error_lab_m": front_lab["rms"] if front_lab else None,
        "front_lab_shift_s": front_lab["shift_s"] if front_lab else None,
        "front_lab_shift_T": front_lab.get("shift_T") if front_lab else None,
        "front_rms_error_vof_m": series_rms_difference(run, ref, "surge_front", "x_front") if ref else None,
        "front_rms_error_vof_free_run_m": series_rms_difference(run, ref, "surge_front", "x_front",
                                                                front_x_max) if ref and front_x_max else None,
        "lab": labs,
        "sensors": {k: _pressure_keys(v) for k, v in sensor_metrics(run, ref, "pressure").items()},
        "force": {k: v for k, v in sensor_metrics(run, ref, "force").items() if k in FORCE_COMPONENTS},
    }
    return entry


def _pressure_keys(m):
    """Pressure sensors carry the issue's key names (peak_pa, impulse_pa_s)."""
    return {"peak_pa": m["peak"], "peak_time_s": m["peak_time_s"], "window_s": m["window_s"],
            "impulse_pa_s": m["impulse"], "peak_rel_error_vof": m["peak_rel_error_vof"],
            "peak_time_error_vof_s": m["peak_time_error_vof_s"],
            "impulse_rel_error_vof": m["impulse_rel_error_vof"]}
