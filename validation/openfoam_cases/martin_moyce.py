# SPDX-License-Identifier: BSD-3-Clause
"""Martin & Moyce (1952) surge front (n^2 = 2) and the fit of one time shift to it.

Data: validation/lab_data/martin-moyce-1952/ (see its README): Z = x_front / a,
T = t sqrt(2 g / a), column a wide and 2a high. The experiment's clock starts when the column
begins to be released, so its fronts lag an instantaneous numerical release: T_exp = T_vof + dT
with dT > 0 (about 0.3 is usual for this comparison).
"""
import csv
from pathlib import Path

import numpy as np

G = 9.81
DATA = Path(__file__).resolve().parents[1] / "lab_data" / "martin-moyce-1952" / "mm1952_table2_surge_front_n2eq2_a2.25in.csv"


def load_table2(path=DATA, column="T_ocellaris"):
    """(T, Z) of table 2, without the initial condition row (T = 0)."""
    rows = [r for r in csv.DictReader(line for line in open(path) if not line.startswith("#"))]
    T = np.array([float(r[column]) for r in rows if r[column]])
    Z = np.array([float(r["Z"]) for r in rows if r[column]])
    keep = T > 0
    return T[keep], Z[keep]


def fit_shift(t, x_front, a, x_max, T_range=(1.0, 3.0), max_shift=0.5, data=None):
    """Fit one shift dT (|dT| <= max_shift) of the VOF front to the table.

    Compared are the table points with T_exp in T_range and Z < x_max / a (the front before the
    obstacle); the VOF front is interpolated at T_exp - dT. dT minimises the RMS relative error
    in Z. Returns dict(shift, max_rel_error, rms_rel_error, points=[(T_exp, Z_exp, Z_vof)]).
    """
    T_exp, Z_exp = data if data is not None else load_table2()
    sel = (T_exp >= T_range[0]) & (T_exp <= T_range[1]) & (Z_exp < x_max / a)
    T_exp, Z_exp = T_exp[sel], Z_exp[sel]
    if T_exp.size == 0:
        raise ValueError("no Martin & Moyce point in the comparison window")
    ok = np.isfinite(x_front)
    T_vof = t[ok] * np.sqrt(2 * G / a)
    Z_vof = x_front[ok] / a

    def errors(shift):
        z = np.interp(T_exp - shift, T_vof, Z_vof, left=np.nan, right=np.nan)
        return (z - Z_exp) / Z_exp, z

    shifts = np.arange(-max_shift, max_shift + 1e-9, 0.001)
    rms = [np.sqrt(np.nanmean(errors(s)[0] ** 2)) for s in shifts]
    best = float(shifts[int(np.nanargmin(rms))])
    rel, z = errors(best)
    return {"shift": best, "max_rel_error": float(np.nanmax(np.abs(rel))),
            "rms_rel_error": float(np.sqrt(np.nanmean(rel ** 2))),
            "points": [(float(a_), float(b), float(c)) for a_, b, c in zip(T_exp, Z_exp, z)]}
