# SPDX-License-Identifier: BSD-3-Clause
"""Time to accuracy: the cheapest SPH run that is as accurate as a chosen VOF run, and their wall times.

Two criteria (issue 12):
- front: the SPH run's front RMS error against the laboratory record (front_rms_error_lab_m) is no worse
  than that of VOF at level VOF_LEVEL;
- pressure: the SPH run's filtered P1-P3 peaks are each within PRESSURE_TOLERANCE of the reference (the
  finest VOF level; filtered_peak_rel_error_vof), and the yardstick is again VOF at VOF_LEVEL.
Among the SPH runs that meet a criterion the one with the least wall time wins; the ratio is VOF's wall
time over it (> 1: SPH is faster). Wall times are as the runs recorded them, each on its own thread count,
so core-seconds (wall x threads) are given beside them. A criterion no run meets says so, with the best
SPH run's error, instead of a ratio.
"""
import math

VOF_LEVEL = 2
PRESSURE_TOLERANCE = 0.15
PRESSURE_SENSORS = ("P1", "P2", "P3")


def _number(x):
    return x is not None and not (isinstance(x, float) and math.isnan(x))


def _worst_pressure_error(entry, sensors):
    """Largest |filtered peak error vs the reference| over sensors; None if one of them has no number."""
    errors = [(entry.get("sensors", {}).get(s) or {}).get("filtered_peak_rel_error_vof") for s in sensors]
    if not errors or not all(_number(e) for e in errors):
        return None
    return max(abs(e) for e in errors)


def _yardstick(entries, levels, level):
    vof = [e for e in entries if e["method"] == "vof" and levels.get(e["label"]) == level]
    return vof[0] if vof else None


def _winner(candidates, error_of, target):
    """(cheapest run meeting error_of(run) <= target, the best run by error) among candidates with a number."""
    scored = [(e, error_of(e)) for e in candidates if _number(error_of(e)) and _number(e.get("wall_s"))]
    if not scored:
        return None, None
    meeting = [(e, err) for e, err in scored if target is not None and err <= target]
    best = min(scored, key=lambda p: p[1])
    return (min(meeting, key=lambda p: p[0]["wall_s"]) if meeting else None), best


def _row(criterion, target_text, vof, error_of, target, sph):
    row = {"criterion": criterion, "target": target_text, "vof_run": vof["label"], "vof_wall_s": vof.get("wall_s"),
           "vof_threads": vof.get("threads"), "vof_error": error_of(vof) if criterion == "front" else None}
    win, best = _winner(sph, error_of, target)
    row.update({"sph_run": None, "sph_wall_s": None, "sph_threads": None, "sph_error": None, "speedup": None,
                "speedup_core_s": None, "best_sph_run": best[0]["label"] if best else None,
                "best_sph_error": best[1] if best else None})
    if win:
        e, err = win
        row.update({"sph_run": e["label"], "sph_wall_s": e["wall_s"], "sph_threads": e.get("threads"), "sph_error": err})
        if _number(vof.get("wall_s")) and e["wall_s"] > 0:
            row["speedup"] = vof["wall_s"] / e["wall_s"]
            if vof.get("threads") and e.get("threads"):
                row["speedup_core_s"] = (vof["wall_s"] * vof["threads"]) / (e["wall_s"] * e["threads"])
    return row


def time_to_accuracy(entries, levels, level=VOF_LEVEL, tolerance=PRESSURE_TOLERANCE, sensors=PRESSURE_SENSORS):
    """Rows for both criteria of one scene's entries (compare/metrics.py run_metrics); levels: label -> VOF level.

    Empty if the scene has no VOF run at `level` or no SPH run."""
    vof = _yardstick(entries, levels, level)
    # A run that stopped early measured only part of the scene, and its wall time is not a whole run's.
    sph = [e for e in entries if e["method"] == "sph" and e.get("status", "completed") == "completed"]
    if vof is None or not sph:
        return []
    rows = []
    front_target = vof.get("front_rms_error_lab_m")
    if _number(front_target):
        rows.append(_row("front", f"front RMS vs lab <= {vof['label']}'s", vof,
                         lambda e: e.get("front_rms_error_lab_m"), front_target, sph))
    if any(s in (vof.get("sensors") or {}) for s in sensors):
        rows.append(_row("pressure", f"filtered {', '.join(sensors)} peaks each within {tolerance:.0%} of the reference",
                         vof, lambda e: _worst_pressure_error(e, sensors), tolerance, sph))
    return rows


def markdown(rows):
    """The report's table of these rows."""
    if not rows:
        return []

    def num(x, scale=1.0, digits=1, unit=""):
        return f"{x * scale:.{digits}f}{unit}" if _number(x) else "–"

    md = ["| criterion | yardstick: run, wall [s] (threads) | its error | cheapest SPH run meeting it, wall [s] (threads) "
          "| its error | VOF wall / SPH wall | in core-seconds | best SPH run (its error) |",
          "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        pct = r["criterion"] == "pressure"
        err = (lambda x: num(x, 100, 1, " %")) if pct else (lambda x: num(x, 1e3, 2, " mm"))
        sph = (f"{r['sph_run']}, {num(r['sph_wall_s'])} ({r['sph_threads'] or '–'})" if r["sph_run"]
               else "none of the runs")
        md.append(f"| {r['target']} | {r['vof_run']}, {num(r['vof_wall_s'])} ({r['vof_threads'] or '–'}) "
                  f"| {err(r['vof_error'])} | {sph} | {err(r['sph_error'])} "
                  f"| {num(r['speedup'], 1, 2)} | {num(r['speedup_core_s'], 1, 2)} "
                  f"| {r['best_sph_run'] or '–'} ({err(r['best_sph_error'])}) |")
    return md
