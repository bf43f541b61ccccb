# SPDX-License-Identifier: BSD-3-Clause
"""Putting two time series on one time base, and fitting a time shift.

Time zero is the release of the column in every run (SPH and VOF alike, docs/results-layout.md),
so runs are compared without any shift. Only lab records with an uncertain time origin get one
fitted shift (fit_time_shift).
"""
import numpy as np


def resample(t, y, t_new):
    """Linear interpolation of y(t) at t_new; nan outside [t0, t_end] and next to a nan sample.

    A nan (e.g. a dry gauge) must stay a gap: plain np.interp over the finite samples would bridge it.
    """
    t, y, t_new = np.asarray(t, float), np.asarray(y, float), np.asarray(t_new, float)
    out = np.full(t_new.shape, np.nan)
    if t.size == 0:
        return out
    if t.size == 1:
        out[t_new == t[0]] = y[0]
        return out
    i = np.clip(np.searchsorted(t, t_new, side="right") - 1, 0, t.size - 2)
    t0, t1, y0, y1 = t[i], t[i + 1], y[i], y[i + 1]
    inside = (t_new >= t[0]) & (t_new <= t[-1])
    with np.errstate(invalid="ignore", divide="ignore"):
        w = np.where(t1 > t0, (t_new - t0) / (t1 - t0), 0.0)
        value = y0 + w * (y1 - y0)
    # an exact hit on a finite sample is valid even if its neighbour is nan
    value = np.where(w == 0.0, y0, np.where(w == 1.0, y1, value))
    out[inside] = value[inside]
    return out


def median_step(t):
    """Median sampling interval [s] of a time array (nan for fewer than 2 samples)."""
    return float(np.median(np.diff(t))) if len(t) > 1 else float("nan")


def common_time_base(t_a, t_b, dt=None):
    """Uniform times [s] over the overlap of two series, at the coarser median step unless dt given.

    The coarser step: resampling the finer series there loses nothing the coarser one has.
    """
    start, end = max(t_a[0], t_b[0]), min(t_a[-1], t_b[-1])
    if dt is None:
        dt = max(median_step(t_a), median_step(t_b))
    if not end > start or not dt > 0:
        return np.empty(0)
    n = int(np.floor((end - start) / dt + 1e-9)) + 1
    return start + dt * np.arange(n)


def rms(values):
    """Root mean square of the finite entries (nan when there is none)."""
    v = np.asarray(values, float)
    v = v[np.isfinite(v)]
    return float(np.sqrt(np.mean(v ** 2))) if v.size else float("nan")


def shifted_error(t_run, y_run, t_ref, y_ref, shift):
    """y_run - y_ref at the reference times, with the reference clock t_ref = t_run + shift."""
    return resample(t_run, y_run, np.asarray(t_ref) - shift) - np.asarray(y_ref)


def fit_time_shift(t_run, y_run, t_ref, y_ref, max_shift, tolerance=1e-6):
    """The shift s [s], |s| <= max_shift, minimising the RMS of y_run(t_ref - s) - y_ref.

    Convention: t_ref = t_run + s, so s > 0 means the reference (lab) clock started s before the
    run's release. A grid search then zooms in (the RMS of a few lab points is not smooth enough
    for a gradient method); the result is within `tolerance` [s] of the grid optimum.
    Points the shifted run does not cover are left out of the RMS. Returns (s, rms, at_bound).
    """
    def cost(s):
        return rms(shifted_error(t_run, y_run, t_ref, y_ref, s))

    lo, hi, best = -max_shift, max_shift, 0.0
    while True:
        grid = np.linspace(lo, hi, 201)
        costs = np.array([cost(s) for s in grid])
        if not np.any(np.isfinite(costs)):
            return float("nan"), float("nan"), False
        k = int(np.nanargmin(costs))
        best, step = float(grid[k]), grid[1] - grid[0]
        if step < tolerance:
            break
        lo, hi = max(best - 2 * step, -max_shift), min(best + 2 * step, max_shift)
    at_bound = abs(abs(best) - max_shift) < 2 * tolerance
    return best, cost(best), at_bound
