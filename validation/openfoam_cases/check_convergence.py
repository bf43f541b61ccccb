#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Check a VOF reference across mesh levels (and, for the 2D dam break, against Martin & Moyce).

    /usr/bin/python3 check_convergence.py RUN_DIR [RUN_DIR ...]

RUN_DIRs are outputs of `run` for one scene at several levels. Printed per level: cells, steps,
wall time, front arrival times, peak pressures/forces; then the differences of each level to the
finest one, and for the 2D scenes (columns of aspect 2, as Martin & Moyce's n^2 = 2) the fitted
Martin & Moyce shift and error.
"""
import csv
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import martin_moyce  # noqa: E402

# Martin & Moyce applies where the column is a wide and 2a high: (a, x_max) with x_max the end of
# the free run of the front (dam break: the obstacle's upstream face; wall impact: the far wall)
MARTIN_MOYCE = {"dam_break_obstacle_2d": (0.1461, 0.292), "wall_impact_2d": (0.4, 1.6)}
# front "arrival" distances reported per scene [m]
ARRIVALS = {"dam_break_obstacle_2d": (0.2, 0.25, 0.29, 0.58), "wall_impact_2d": (0.8, 1.2, 1.59),
            "tall_column_3d": (0.6, 0.8, 0.89)}


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    data = np.array([[float(v) for v in r] for r in rows[1:]])
    return rows[0], data


def arrival_time(t, x, x_at):
    """First time the front reaches x_at (linear between samples); nan if never."""
    hit = np.nonzero(x >= x_at)[0]
    if hit.size == 0:
        return np.nan
    i = hit[0]
    if i == 0 or not np.isfinite(x[i - 1]):
        return float(t[i])
    return float(t[i - 1] + (x_at - x[i - 1]) / (x[i] - x[i - 1]) * (t[i] - t[i - 1]))


def summarise(run_dir, t_max=np.inf):
    """Per-run figures; peaks are searched for t <= t_max (the shortest run's end) so that levels
    run to different end times are compared over the same window."""
    run_dir = Path(run_dir)
    run = json.loads((run_dir / "run.json").read_text())
    out = {"run": run, "dir": str(run_dir), "arrival": {}, "peaks": {}, "first_wet": {},
           "front": None}
    m = run_dir / "measurements"
    if (m / "surge_front.csv").exists():
        _, d = read_csv(m / "surge_front.csv")
        out["front"] = d
        for xa in ARRIVALS.get(run["scene"], ()):
            out["arrival"][xa] = arrival_time(d[:, 0], d[:, 1], xa)
    for name in ("pressure", "force"):
        if (m / (name + ".csv")).exists():
            head, d = read_csv(m / (name + ".csv"))
            d = d[d[:, 0] <= t_max + 1e-9]
            for j, h in enumerate(head[1:], start=1):
                col = d[:, j]
                k = int(np.nanargmax(col))
                out["peaks"][h] = (float(col[k]), float(d[k, 0]))
                if name == "force":  # forces also peak negative (returning wave, jet landing)
                    k = int(np.nanargmin(col))
                    out["peaks"][h.replace(" [", " min [")] = (float(col[k]), float(d[k, 0]))
    if (m / "velocity.csv").exists():
        # the probe is nan until water reaches it: its first wet reading and the peak after
        head, d = read_csv(m / "velocity.csv")
        d = d[d[:, 0] <= t_max + 1e-9]
        for j, h in enumerate(head[1:], start=1):
            wet = np.nonzero(np.isfinite(d[:, j]))[0]
            if wet.size:
                out["first_wet"][h] = (float(d[wet[0], j]), float(d[wet[0], 0]))
                k = int(np.nanargmax(d[:, j]))
                out["peaks"][h] = (float(d[k, j]), float(d[k, 0]))
    return out


def unit(header):
    """The unit part of a CSV header, "[N]" of "Fx min [N]"."""
    return header[header.find("["):]


def front_difference(a, b, t_max=None):
    """Max |x_a - x_b| over the coarser's sample times (both sampled every 1 ms)."""
    ta, xa = a[:, 0], a[:, 1]
    xb = np.interp(ta, b[:, 0], b[:, 1])
    sel = np.isfinite(xa) & np.isfinite(xb)
    if t_max is not None:
        sel &= ta <= t_max
    return float(np.max(np.abs(xa[sel] - xb[sel])))


def main(dirs):
    t_max = min(json.loads((Path(d) / "run.json").read_text())["end_time_s"] for d in dirs)
    runs = sorted((summarise(d, t_max) for d in dirs), key=lambda s: s["run"]["level"])
    scene = runs[0]["run"]["scene"]
    if any(r["run"]["scene"] != scene for r in runs):
        sys.exit("check_convergence: runs of different scenes given")
    print("scene %s (peaks over t <= %g s)" % (scene, t_max))
    for r in runs:
        run = r["run"]
        print("\nlevel %d: %d cells, %d steps, end %.3g s, interFoam %.1f s on %d rank(s), dx_min %.4g m"
              % (run["level"], run["cells"], run["steps"], run["end_time_s"], run["wall_s"],
                 run["threads"], run["resolution_m"]))
        for xa, ta in r["arrival"].items():
            print("  front reaches x = %.3f m at t = %.4f s" % (xa, ta))
        for h, (v, t) in r["peaks"].items():
            print("  peak %-10s %12.2f at t = %.4f s" % (h, v, t))
        for h, (v, t) in r["first_wet"].items():
            print("  first wet %-5s %12.2f at t = %.4f s" % (h, v, t))
    fine = runs[-1]
    for r in runs[:-1]:
        print("\nlevel %d vs level %d:" % (r["run"]["level"], fine["run"]["level"]))
        if r["front"] is not None:
            t_end = min(r["run"]["end_time_s"], fine["run"]["end_time_s"])
            print("  front: max |dx| = %.4f m over the run" % front_difference(r["front"], fine["front"], t_end))
            if scene in MARTIN_MOYCE:
                x_end = MARTIN_MOYCE[scene][1]
                t_obst = arrival_time(fine["front"][:, 0], fine["front"][:, 1], x_end - 0.002)
                print("  front: max |dx| = %.4f m before it reaches x = %.3f m (t <= %.3f s)"
                      % (front_difference(r["front"], fine["front"], t_obst), x_end, t_obst))
        for xa, ta in r["arrival"].items():
            print("  arrival at x = %.3f m: dt = %+.4f s" % (xa, ta - fine["arrival"][xa]))
        for h, (v, _) in r["peaks"].items():
            if h not in fine["peaks"]:
                continue
            vf = fine["peaks"][h][0]
            scale = max(abs(w) for k, (w, _) in fine["peaks"].items() if unit(k) == unit(h))
            if abs(vf) < 0.05 * scale:   # a component near zero (Fz in 3D): a ratio means nothing
                print("  peak %-10s %+9.2f    (%.2f vs %.2f)" % (h, v - vf, v, vf))
            else:
                print("  peak %-10s %+7.1f %% (%.2f vs %.2f)" % (h, 100 * (v - vf) / abs(vf), v, vf))
        for h, (v, t) in r["first_wet"].items():
            if h in fine["first_wet"]:
                vf, tf = fine["first_wet"][h]
                print("  first wet %-5s %+7.1f %% (%.2f vs %.2f), dt = %+.4f s"
                      % (h, 100 * (v - vf) / abs(vf), v, vf, t - tf))
    if scene in MARTIN_MOYCE:
        a, x_max = MARTIN_MOYCE[scene]
        print("\nMartin & Moyce table 2 (T = t sqrt(2g/a), a = %.4f m, Z = x/a; 1 <= T_exp <= 3, x < %.3f m):"
              % (a, x_max))
        for r in runs:
            d = r["front"]
            fit = martin_moyce.fit_shift(d[:, 0], d[:, 1], a, x_max)
            print("  level %d: shift dT = %+.3f, max rel. error %.2f %%, rms %.2f %% over %d points: %s"
                  % (r["run"]["level"], fit["shift"], 100 * fit["max_rel_error"],
                     100 * fit["rms_rel_error"], len(fit["points"]),
                     " ".join("(T %.2f Z %.2f vof %.3f)" % p for p in fit["points"])))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
