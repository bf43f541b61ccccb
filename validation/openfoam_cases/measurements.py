# SPDX-License-Identifier: BSD-3-Clause
"""From sampled VOF fields to the quantities of docs/results-layout.md.

Each function takes the readers' arrays and returns (times, columns) with columns a list of 1-D
arrays, one per CSV column. The definitions (isovalue 0.5 etc.) are the documented ones.
"""
import numpy as np


def front_on_line(x, alpha, iso):
    """Largest x on a line where alpha >= iso, refined to the iso crossing; nan if none.

    x must increase along the line. The crossing is placed by linear interpolation between the
    last sample at or above iso and the next one (below iso), so the front moves smoothly rather
    than in steps of the sample spacing.
    """
    wet = np.nonzero(alpha >= iso)[0]
    if wet.size == 0:
        return np.nan
    i = wet[-1]
    if i + 1 < len(x) and alpha[i] > alpha[i + 1]:
        frac = (alpha[i] - iso) / (alpha[i] - alpha[i + 1])
        return float(x[i] + frac * (x[i + 1] - x[i]))
    return float(x[i])


def surge_front(series_by_set, iso):
    """x_front(t) = the largest front over all floor lines (2D: up/downstream of the obstacle,
    3D: several lines across the width). series_by_set: {name: [(t, coords, values)]}."""
    times = None
    fronts = []
    for name, series in sorted(series_by_set.items()):
        t = np.array([s[0] for s in series])
        f = np.array([front_on_line(c[:, 0], v, iso) if v.size else np.nan for _, c, v in series])
        if times is None:
            times = t
        elif len(t) != len(times) or np.any(np.abs(t - times) > 1e-12):
            raise ValueError("set %s was sampled at other times than the others" % name)
        fronts.append(f)
    stacked = np.vstack(fronts)
    all_nan = np.all(np.isnan(stacked), axis=0)
    front = np.where(all_nan, np.nan, np.nanmax(np.where(np.isnan(stacked), -np.inf, stacked), axis=0))
    return times, [front]


def gauge_height(series, iso):
    """Water depth on a vertical line: the integral of alpha.water over the height.

    nan when no sample on the line reaches iso (a dry gauge, as SPH writes nan without fluid).
    """
    t = np.array([s[0] for s in series])
    h = []
    for _, c, v in series:
        if v.size < 2 or np.max(v) < iso:
            h.append(np.nan)
            continue
        y = c[:, 0]
        # integral of alpha dy, plus the two end gaps (points start/end a hair inside the mesh)
        h.append(float(np.trapz(v, y) + v[0] * (y[0] - 0.0)))
    return t, [np.array(h)]


def merge_on_time(parts):
    """Join several (times, columns) on their common times (probes written every step share
    their times; rows present in only some are dropped)."""
    common = parts[0][0]
    for t, _ in parts[1:]:
        common = np.intersect1d(common, t)
    cols = []
    for t, c in parts:
        idx = np.searchsorted(t, common)
        cols.extend(col[idx] for col in c)
    return common, cols


def masked_by_alpha(values, alpha, iso):
    """values where the local alpha.water >= iso, nan elsewhere (no fluid near the probe)."""
    return np.where(alpha >= iso, values, np.nan)
