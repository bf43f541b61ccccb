# SPDX-License-Identifier: BSD-3-Clause
"""Laboratory records kept in the project, in the variables of a run (SI units, lab clock).

A LabRecord says which run measurement and quantity it is compared with, its points, which of them
enter the error (the comparison window) and whether its time origin is uncertain (then one time
shift is fitted, see align.fit_time_shift). Datasets plug in through LOADERS: a scene name maps to
functions returning LabRecords, so a new dataset (e.g. Yeh & Petroff's force on the column of
tall_column_3d, Koshizuka & Oka's front) is one loader reading its files under validation/lab_data/
and one line in LOADERS; metrics and plots need no change.
"""
import csv
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

G = 9.81  # gravity [m/s^2], as in the scenes and the VOF cases
LAB_DIR = Path(__file__).resolve().parents[1] / "validation" / "lab_data"
MARTIN_MOYCE_TABLE2 = LAB_DIR / "martin-moyce-1952" / "mm1952_table2_surge_front_n2eq2_a2.25in.csv"


@dataclass
class LabRecord:
    """Lab points `time` [s] (lab clock) and `value` [unit] of run quantity measurement/quantity."""
    name: str
    measurement: str
    quantity: str
    unit: str
    time: np.ndarray
    value: np.ndarray
    selected: np.ndarray          # bool per point: inside the comparison window
    time_origin_uncertain: bool   # True: fit one shift t_lab = t_run + shift
    max_shift_s: float = 0.0      # bound of that shift [s]
    scales: dict = field(default_factory=dict)  # e.g. {"a": column width [m]} for Z-T plots
    window: str = ""              # the comparison window, in words (for the report)


def read_commented_csv(path):
    """Rows (dicts) of a CSV whose leading '#' lines are comments (the lab_data convention)."""
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def martin_moyce_front(a, x_max, T_range=(1.0, 3.0), max_shift_T=0.5, path=MARTIN_MOYCE_TABLE2,
                       column="T_ocellaris"):
    """Martin & Moyce (1952) table 2 (n^2 = 2) scaled to a column of width a [m].

    Z = x_front / a and T = t sqrt(2 g / a), so x = Z a [m] and t = T / sqrt(2 g / a) [s]. The
    initial-condition row (T = 0) is dropped. Compared are the points with T_range[0] <= T <= T_range[1]
    and x < x_max (the free run before the first obstacle or wall). The lab clock started with the
    opening of the release, not at an instantaneous release, so its time origin is uncertain: one
    shift up to max_shift_T (in T) is fitted.
    """
    rows = [r for r in read_commented_csv(path) if r[column].strip()]
    T = np.array([float(r[column]) for r in rows])
    Z = np.array([float(r["Z"]) for r in rows])
    keep = T > 0
    T, Z = T[keep], Z[keep]
    rate = np.sqrt(2 * G / a)  # dT/dt [1/s]
    x = Z * a
    selected = (T >= T_range[0]) & (T <= T_range[1]) & (x < x_max)
    return LabRecord(
        name="Martin & Moyce (1952) table 2", measurement="surge_front", quantity="x_front",
        unit="m", time=T / rate, value=x, selected=selected, time_origin_uncertain=True,
        max_shift_s=max_shift_T / rate, scales={"a": a, "T_per_s": rate},
        window=f"{T_range[0]:g} <= T <= {T_range[1]:g} and x < {x_max:g} m (a = {a:g} m)")


def read_two_columns(path):
    """(t, y) of a whitespace-separated two-column file; non-numeric lines (comments, headers) are
    skipped and the points sorted by time (digitised records are not monotonic)."""
    pts = []
    for line in open(path, errors="replace"):
        parts = line.split()
        try:
            pts.append((float(parts[0]), float(parts[1])))
        except (ValueError, IndexError):
            continue
    pts.sort()
    return np.array([p[0] for p in pts]), np.array([p[1] for p in pts])


def koshizuka_oka_front(L, x_max, T_range=(1.0, 3.0), max_shift_T=0.5,
                        path=LAB_DIR / "koshizuka-oka-1996" / "dualsphysics_EXP_X-DamTipPosition_Koshizuka_Oka_1996.txt"):
    """Koshizuka & Oka (1996) front, column L wide and 2L high, from DualSPHysics' copy scaled to
    L = 1 m: x = X L [m], t = T / sqrt(2 g / L) with T = t_file sqrt(2 g / 1 m). Window and shift as
    for Martin & Moyce (the same gate-release lag)."""
    t1, X = read_two_columns(path)
    T = t1 * np.sqrt(2 * G / 1.0)
    rate = np.sqrt(2 * G / L)
    x = X * L
    selected = (T >= T_range[0]) & (T <= T_range[1]) & (x < x_max)
    return LabRecord(
        name="Koshizuka & Oka (1996)", measurement="surge_front", quantity="x_front", unit="m",
        time=T / rate, value=x, selected=selected, time_origin_uncertain=True, max_shift_s=max_shift_T / rate,
        scales={"a": L, "T_per_s": rate}, window=f"{T_range[0]:g} <= T <= {T_range[1]:g} and x < {x_max:g} m (L = {L:g} m)")


YEH_PETROFF = LAB_DIR / "yeh-petroff-tall-column"


def yeh_petroff_force(max_shift_s=0.2, path=YEH_PETROFF / "pysph_force_fig18_raad_bidoae_2005.txt"):
    """Net streamwise force on the column [N] (PySPH's digitisation of Raad & Bidoae 2005, Fig. 18),
    compared over 0-1.5 s. Its time origin is not documented and seems to differ from the velocity
    record's, so one shift (at most 0.2 s) is fitted and reported."""
    t, F = read_two_columns(path)
    return LabRecord(name="Yeh & Petroff force (Raad & Bidoae 2005 Fig. 18)", measurement="force", quantity="Fx",
                     unit="N", time=t, value=F, selected=(t >= 0) & (t <= 1.5), time_origin_uncertain=True,
                     max_shift_s=max_shift_s, window="0 <= t_lab <= 1.5 s", scales={"peak": True})


def yeh_petroff_velocity(max_shift_s=0.5, path=YEH_PETROFF / "pysph_velocity_fig17_raad_bidoae_2005.txt"):
    """Streamwise velocity at the probe [m/s] (PySPH's digitisation of Fig. 17). The record starts at
    2.2 m/s, so its t = 0 is about the bore's arrival (PySPH shifts its runs by -0.238 s): one shift,
    at most 0.5 s, is fitted and reported."""
    t, u = read_two_columns(path)
    return LabRecord(name="Yeh & Petroff velocity (Raad & Bidoae 2005 Fig. 17)", measurement="velocity",
                     quantity="ux", unit="m/s", time=t, value=u, selected=np.ones(t.shape, bool),
                     time_origin_uncertain=True, max_shift_s=max_shift_s, window="the whole record",
                     scales={"peak": True})


# Scene -> loaders of the lab records that apply to it. Both 2D scenes have Martin & Moyce's
# aspect n^2 = 2 (column a wide, 2a high); x_max is the first obstacle or wall in the front's way.
LOADERS = {
    "dam_break_obstacle_2d": [lambda: martin_moyce_front(a=0.1461, x_max=0.292)],
    "wall_impact_2d": [lambda: martin_moyce_front(a=0.4, x_max=1.6), lambda: koshizuka_oka_front(L=0.4, x_max=1.6)],
    "tall_column_3d": [yeh_petroff_force, yeh_petroff_velocity],
}


def records_for(scene):
    """The lab records that apply to a scene (empty list when the project has none)."""
    return [load() for load in LOADERS.get(scene, [])]
