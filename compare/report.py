# SPDX-License-Identifier: BSD-3-Clause
"""Build metrics.json, report.md and the plots from existing results folders.

Runs are grouped by scene; each scene's reference is its finest VOF run (highest level, else
smallest resolution_m). Used by `compare/report DIR...` and by `compare/campaign`.
"""
import json
import math
from pathlib import Path

import filters
import gci
import lab_data
import metrics
import plots
import report_uncertainty as ru
import scene_facts
import snapshots
import time_to_accuracy as tta
import uncertainty
from results_reader import read_run

DEFINITIONS = {
    "time_zero": "t = 0 is the release of the column in every run (SPH and VOF); runs are compared without shift",
    "front_rms_error_lab_m": "RMS [m] of x_run(t_lab - s) - x_lab over the lab window, one shift s fitted per run "
                             "(t_lab = t_run + s; Martin & Moyce: 1 <= T <= 3 and x < first obstacle)",
    "front_rms_error_vof_m": "RMS [m] of x_run - x_ref on a uniform common time base (overlap, coarser step), "
                             "whole run, ref = finest VOF level; *_free_run_m: only until x_ref first comes within 2 mm of the first obstacle",
    "peak": "raw peak: the largest sample as the run wrote it (nan counted as 0, the dry value); "
            "filtered peak: the largest value of the filtered series; times are those of the peaks",
    "rise_time_s": f"on the filtered series: from where it last rose through {metrics.RISE_LOW:.0%} of its peak "
                   f"before the peak to where it first reached {metrics.RISE_HIGH:.0%} (crossings interpolated)",
    "raw_to_filtered_ratio": "raw peak / filtered peak (1 = no ringing on the peak)",
    "impact_window": f"on the reference's filtered series: from where it last rose through {metrics.IMPACT_THRESHOLD:.0%} "
                     f"of its filtered peak before that peak to {metrics.IMPACT_AFTER_S * 1e3:g} ms after it; one window "
                     "for every run of the scene (window_from names it); without a reference each run's own filtered series",
    "impulse": "integral of the raw series over the impact window [Pa s] (force: [N s] per metre of span in 2D), "
               "trapezoid, ends interpolated; filtered_impulse: the same of the filtered series",
    "relative_error": "(run - ref) / |ref|; peak time errors t_peak - t_peak,ref",
    "pressure_filtered_peak_mean_abs_error_vof": "mean of |filtered_peak_rel_error_vof| over "
                                                 f"{', '.join(metrics.SUMMARY_SENSORS)} (where present)",
    "uncertainty_gci": "grid-convergence index of each quantity over each method's resolution series (h = resolution_m: "
                       "SPH dx, VOF cell edge): three or more levels, Celik et al. 2008 on the three finest (observed "
                       f"order p, extrapolated value, GCI_fine = {gci.SAFETY_FACTOR_THREE:g} |phi1 - phi2| / (r21^p - 1)); "
                       f"two levels, Roache's GCI with the formal order and Fs = {gci.SAFETY_FACTOR_TWO:g}; "
                       f"oscillatory (eps32/eps21 < 0) or divergent (differences not shrinking, or order below {gci.P_MIN:g}) "
                       "series get no number; "
                       "per level: that run as the fine level of its next coarser one or two",
    "uncertainty_formal_order": "; ".join(f"{m}: {o:g} ({gci.FORMAL_ORDER_REASON[m]})"
                                          for m, o in gci.FORMAL_ORDER.items()),
    "time_to_accuracy": f"per scene, among the SPH runs that completed (status): the cheapest (least wall_s) whose front_rms_error_lab_m is no worse than "
                        f"VOF level {tta.VOF_LEVEL}'s, and the cheapest whose filtered "
                        f"{', '.join(tta.PRESSURE_SENSORS)} peaks are each within {tta.PRESSURE_TOLERANCE:.0%} of the "
                        "reference (|filtered_peak_rel_error_vof|); speedup = VOF wall_s / SPH wall_s, speedup_core_s "
                        "the same of wall_s x threads; no SPH run meeting it: none, with the best run's error",
    "uncertainty_verdict": "E = S - D (S the series' finest run, D the reference's value; against the lab, E = the "
                           "RMS error itself); u_val = sqrt(u_num^2 + u_ref^2) with every u the GCI itself (an expanded, "
                           "~95 % uncertainty, not divided by a coverage factor), u_ref the reference series' GCI or the "
                           "lab record's stated scatter; |E| <= u_val: agree within uncertainty, > u_val: differ beyond "
                           "uncertainty, undetermined where a part of u_val is unknown and |E| exceeds the known part",
}
# Above this raw/filtered ratio of the reference the filter cuts the reference's own peak: report it.
REFERENCE_CUT_WARNING = 1.10


def definitions(cutoff_hz=filters.CUTOFF_HZ, order=filters.ORDER):
    """DEFINITIONS plus the filter actually used."""
    return {**DEFINITIONS, "filter": filters.describe(cutoff_hz, order), "filter_cutoff_hz": cutoff_hz,
            "filter_order": order,
            "filter_reason": f"default {filters.CUTOFF_HZ:g} Hz: {filters.REASON}; at least {filters.MIN_CUTOFF_HZ:g} Hz"}


def choose_reference(runs):
    """The finest VOF run (None if there is no VOF run)."""
    vof = [r for r in runs if r.method == "vof"]
    if not vof:
        return None
    return max(vof, key=lambda r: (r.info.get("level", 0), -r.resolution_m))


def _order(runs):
    """SPH before VOF, the shipped model before its variants, coarse to fine."""
    return sorted(runs, key=lambda r: (r.method, r.variant or "", -r.resolution_m))


def distinct_labels(runs):
    """Runs that would share a legend label (e.g. two SPH model variants at the same spacing) get
    their folder name added, so tables and plots can tell them apart."""
    labels = [r.label for r in runs]
    for r in runs:
        if labels.count(r.label) > 1:
            r.info["resolution_label"] = f"{r.info.get('resolution_label', '')} ({r.path.name})"
    return runs


def build(run_dirs, out_dir, filter_hz=filters.CUTOFF_HZ):
    """Read the runs, write everything into out_dir; returns the metrics dict.

    filter_hz: the low-pass cut-off [Hz] for every run (ValueError below filters.MIN_CUTOFF_HZ).
    """
    filter_hz = filters.check_cutoff(filter_hz)
    out_dir = Path(out_dir)
    runs = distinct_labels([read_run(d) for d in run_dirs])
    out_dir.mkdir(parents=True, exist_ok=True)
    defs = definitions(filter_hz)
    result = {"generated_by": "compare/report", "definitions": defs, "references": {},
              "runs": [], "uncertainty": {}, "time_to_accuracy": {}, "plots": [], "notes": []}
    md = ["<!-- SPDX-License-Identifier: BSD-3-Clause -->", "# Comparison report", "",
          "Generated by `compare/report` (definitions: compare/README.md and the end of this page).", ""]
    for scene in sorted({r.scene for r in runs}):
        group = _order([r for r in runs if r.scene == scene])
        md += _scene(scene, group, out_dir, result, filter_hz)
    md += ["## Definitions", ""] + [f"- **{k}**: {v}" for k, v in defs.items()] + [""]
    with open(out_dir / "metrics.json", "w") as f:
        json.dump(result, f, indent=2, allow_nan=False, default=_json_default)
    (out_dir / "report.md").write_text("\n".join(md) + "\n")
    return result


def _json_default(o):
    return float(o) if hasattr(o, "__float__") else str(o)


def _clean(o):
    """nan -> None so that metrics.json is strict JSON."""
    if isinstance(o, dict):
        return {k: _clean(v) for k, v in o.items()}
    if isinstance(o, list):
        return [_clean(v) for v in o]
    if isinstance(o, float) and not math.isfinite(o):
        return None
    return o


def _scene(scene, runs, out_dir, result, filter_hz):
    facts = scene_facts.facts(scene)
    ref = choose_reference(runs)
    records = lab_data.records_for(scene)
    entries = [_clean(metrics.run_metrics(r, ref, records, facts.get("free_run_x_max"), filter_hz)) for r in runs]
    result["runs"] += entries
    result["references"][scene] = ref.label if ref else None
    unc = uncertainty.scene_uncertainty(runs, entries, ref, records)
    result["uncertainty"][scene] = _clean(unc)
    level_u = ru.level_lookup(unc)
    mm_fits = {e["label"]: next((l for l in e["lab"] if "shift_T" in l), None) for e in entries}
    mm_fits = {k: v for k, v in mm_fits.items() if v}

    md = [f"## Scene `{scene}`", "",
          f"Reference: **{ref.label}** ({ref.path})." if ref else "No VOF run: no reference, VOF errors left out.", ""]
    md += ["| run | particles / cells | wall [s] | threads | front RMS vs lab [mm] | its GCI [mm] | lab shift [ms] (dT) "
           "| front RMS vs ref, whole run [mm] | before obstacle [mm] |", "|---|---|---|---|---|---|---|---|---|"]
    for e in entries:
        size = e["particles"] if e["particles"] is not None else e["cells"]
        stopped = "" if e.get("status", "completed") == "completed" else \
            f" (**{e['status']}** at t = {ru.fmt(e.get('end_time_s'), 1, 3)} s)"
        md.append(f"| {e['label']}{stopped} | {size} | {ru.fmt(e['wall_s'])} | {e['threads'] or '–'} "
                  f"| {ru.fmt(e['front_rms_error_lab_m'], 1e3, 2)} "
                  f"| {ru.u_cell(level_u(e['label'], uncertainty.FRONT_LAB), 1e3, 2, long=True)} "
                  f"| {ru.fmt(e['front_lab_shift_s'], 1e3, 1, True)} ({ru.fmt(e['front_lab_shift_T'], 1, 3, True)}) "
                  f"| {ru.fmt(e['front_rms_error_vof_m'], 1e3, 2)} | {ru.fmt(e['front_rms_error_vof_free_run_m'], 1e3, 2)} |")
    md += ["", "GCI: the numerical uncertainty of that run's value (grid-convergence index, see "
               "\"Numerical uncertainty\" below): p = the observed order; \"2 levels\": Roache's Fs = 3 with the "
               "formal order; oscillatory / divergent series get no number; the coarsest run of a series has none."]
    if any(e.get("status", "completed") != "completed" for e in entries):
        md += ["", "**A run marked unstable or interrupted stopped before its end time** (run.json's status): its "
                   "values cover the time up to the stop, its wall time is not a whole run's, and time to accuracy "
                   "leaves it out."]
    tta_rows = tta.time_to_accuracy(entries, {r.label: r.info.get("level") for r in runs if r.method == "vof"})
    result["time_to_accuracy"][scene] = _clean(tta_rows)
    if tta_rows:
        md += ["", f"### Time to accuracy (against VOF level {tta.VOF_LEVEL})", ""] + tta.markdown(tta_rows)
        md += ["", "The cheapest SPH run as accurate as the VOF run on each criterion, and VOF's wall time over "
                   "its; each run on its own thread count (interFoam runs serially here), so core-seconds too. "
                   "Errors as in the tables above and below."]
    for lab in {l["record"]: l for e in entries for l in e["lab"]}.values():
        md += ["", f"Lab record: {lab['record']}, window {lab['window']}; shift s: t_lab = t_run + s "
                   "(s > 0: the lab clock started before the numerical release)."]
        if any(l["shift_at_bound"] for e in entries for l in e["lab"]):
            md.append("**Warning:** a fitted shift sits at its bound; the fit is not trustworthy.")
    others = [(e, l) for e in entries for l in e["lab"] if "shift_T" not in l]
    if others:
        md += ["", "### Against the other laboratory records", "",
               "One time shift s fitted per run and record (t_lab = t_run + s); peaks over the lab window, on the lab clock.", "",
               "| run | record | RMS error | its GCI | shift [ms] | run peak (t [s]) | its GCI | lab peak (t [s]) | peak rel. error |",
               "|---|---|---|---|---|---|---|---|---|"]
        for e, l in others:
            rp = f"{ru.fmt(l.get('run_peak'), 1, 3)} ({ru.fmt(l.get('run_peak_time_s'), 1, 3)})" if "run_peak" in l else "–"
            lp = f"{ru.fmt(l.get('lab_peak'), 1, 3)} ({ru.fmt(l.get('lab_peak_time_s'), 1, 3)})" if "lab_peak" in l else "–"
            u_rms = ru.u_cell(level_u(e["label"], f"lab:{l['record']}/rms"), 1, 4)
            u_peak = ru.u_cell(level_u(e["label"], f"lab:{l['record']}/run_peak"), 1, 3)
            md.append(f"| {e['label']} | {l['record']} | {ru.fmt(l['rms'], 1, 4)} | {u_rms} | {ru.fmt(l['shift_s'], 1e3, 1, True)} "
                      f"| {rp} | {u_peak} | {lp} | {ru.fmt(l.get('peak_rel_error_lab'), 100, 1, True)}{' %' if 'peak_rel_error_lab' in l else ''} |")
    sensors = sorted({s for e in entries for s in e["sensors"]}, key=lambda s: (len(s), s))
    forces = sorted({s for e in entries for s in e["force"]})
    if sensors or forces:
        md += ["", "### Impact pressure and force: raw and filtered", ""] + _filter_text(filter_hz, ref)
        md += _reference_cut_notes(scene, entries, ref, result)
    if sensors:
        md += ["", "#### Pressure per sensor", "", _IMPACT_HEAD.format(what="sensor", unit="Pa", iunit="Pa s"), _IMPACT_RULE]
        for s in sensors:
            for e in entries:
                m = e["sensors"].get(s)
                if m:
                    u_cell = ru.impact_u_cell(level_u, e["label"], f"sensors/{s}", ("filtered_peak_pa", "peak_pa", "impulse_pa_s"), (0, 0, 2))
                    md.append(_impact_row(e["label"], s, m, "peak_pa", "filtered_peak_pa", "impulse_pa_s", 0, 2, u_cell))
    if forces:
        unit = next(e["force"][s]["unit"] for e in entries for s in forces if s in e["force"])
        md += ["", "#### Force on the body (per metre of span in 2D)", "",
               _IMPACT_HEAD.format(what="component", unit=unit, iunit=f"{unit} s"), _IMPACT_RULE]
        for s in forces:
            for e in entries:
                m = e["force"].get(s)
                if m:
                    u_cell = ru.impact_u_cell(level_u, e["label"], f"force/{s}", ("filtered_peak", "peak", "impulse"), (1, 1, 3))
                    md.append(_impact_row(e["label"], s, m, "peak", "filtered_peak", "impulse", 1, 3, u_cell))
    if sensors or forces:
        md += ["", "GCI column: the numerical uncertainty (grid-convergence index) of that run's filtered peak / raw peak / "
                   "impulse, in the table's units; * two levels (Roache, Fs = 3, formal order assumed); osc. oscillatory, "
                   "div. divergent (no number); – the coarsest run of its series."]
    md += ru.uncertainty_section(scene, unc, entries, ref, records, result)
    md += ["", "### Plots", ""]
    made = []
    ref_members = next((m for _, m in uncertainty.series_of(runs)[0] if ref is not None and ref in m), None)
    band_text = _band_text(ref, ref_members)
    band = _reference_band(ref, ref_members, "surge_front", "x_front")
    p = plots.front(runs, ref, records, mm_fits, out_dir / f"{scene}_front.png", band)
    made.append((p, f"surge front vs time, and in Martin & Moyce's Z-T variables; {band_text}"))
    for meas, ylabel, title, what in (("pressure", "p", "pressure", "pressure vs time per sensor"),
                                      ("force", "force", "force (2D: per metre of span)", "force on the body vs time")):
        names = ref.measurements[meas].columns if ref is not None and meas in ref.measurements else {}
        bands = {n: _reference_band(ref, ref_members, meas, n, filter_hz) for n in names}
        p = plots.columns(runs, ref, meas, out_dir / f"{scene}_{meas}.png", ylabel, title, filter_hz, bands=bands)
        if p:
            made.append((p, f"{what}: filtered at {filter_hz:g} Hz (thick) over the raw series (thin, light); "
                            f"{band_text} (of the filtered curve)"))
    spectrum_runs = _finest_per_variant([r for r in runs if r.method == "sph"]) + ([ref] if ref else [])
    p, what = plots.spectrum(spectrum_runs, ref, filter_hz, out_dir / f"{scene}_spectrum.png")
    if p:
        made.append((p, f"amplitude spectrum of {what} over the whole record: finest SPH run of each model "
                        "against the reference, filter cut-off dashed"))
    keys = ("front_rms_error_lab_m", "front_rms_error_vof_m", "pressure_filtered_peak_mean_abs_error_vof")
    bars = {e["label"]: {k: (level_u(e["label"], k) or {}).get("gci") for k in keys} for e in entries}
    p = plots.speed_vs_error([e for e in entries], out_dir / f"{scene}_speed_vs_error.png", bars)
    made.append((p, "wall time vs front error and vs the mean |filtered peak error| of "
                    f"{', '.join(metrics.SUMMARY_SENSORS)}, one marker per run, Pareto front dotted; error bars: "
                    "+- the run's GCI of that error (its series' grid convergence, this run as the fine level), "
                    "open markers: no number (oscillatory, divergent, or the coarsest run of its series); red crosses: runs "
                    "that stopped early, at their partial wall time, off the Pareto front"))
    sph = [r for r in runs if r.method == "sph" and r.particle_files()]
    sph_snap = min(sph, key=lambda r: r.resolution_m) if sph else None
    vof_snap = _vof_with_fields(runs, facts.get("snapshot_times", ()), ref)
    if facts.get("snapshot_times") and (sph_snap or vof_snap):
        p, missing, rows = snapshots.snapshot_figure(sph_snap, vof_snap, facts["snapshot_times"],
                                                     out_dir / f"{scene}_snapshots.png", facts)
        if p:
            made.append((p, f"snapshots at t = {', '.join(f'{t:g}' for t in rows)} s: "
                            f"{sph_snap.label if sph_snap else 'no SPH particles'} | "
                            f"{vof_snap.label if vof_snap else 'no VOF case'}"))
        if missing:
            note = (f"{scene}: VOF fields missing at t = {', '.join(f'{t:g}' for t in missing)} s "
                    f"({vof_snap.label if vof_snap else 'no VOF case'}); those rows show the SPH panel alone.")
            result["notes"].append(note)
            md += [f"Note: {note}", ""]
    elif not sph_snap:
        result["notes"].append(f"{scene}: no SPH run with particles/ and no VOF fields: no snapshots.")
    for p, what in made:
        result["plots"].append(p.name)
        md += [f"**{what}**", "", f"![{what}]({p.name})", ""]
    return md


_IMPACT_HEAD = ("| run | {what} | raw peak [{unit}] | filtered peak [{unit}] | raw / filtered | t peak raw / filtered [s] "
                "| rise [ms] | impulse [{iunit}] | filtered peak error vs ref | raw peak error vs ref "
                "| t filtered peak - ref [ms] | impulse error vs ref | GCI filtered / raw peak / impulse |")
_IMPACT_RULE = "|---|---|---|---|---|---|---|---|---|---|---|---|---|"


def _impact_row(label, name, m, peak, filtered_peak, impulse, digits, impulse_digits, u_cell="–"):
    def pct(key):
        return f"{ru.fmt(m[key], 100, 1, True)} %" if m[key] is not None else "–"
    return (f"| {label} | {name} | {ru.fmt(m[peak], 1, digits)} | {ru.fmt(m[filtered_peak], 1, digits)} "
            f"| {ru.fmt(m['raw_to_filtered_ratio'], 1, 2)} | {ru.fmt(m['peak_time_s'], 1, 4)} / {ru.fmt(m['filtered_peak_time_s'], 1, 4)} "
            f"| {ru.fmt(m['rise_time_s'], 1e3, 1)} | {ru.fmt(m[impulse], 1, impulse_digits)} | {pct('filtered_peak_rel_error_vof')} "
            f"| {pct('peak_rel_error_vof')} | {ru.fmt(m['filtered_peak_time_error_vof_s'], 1e3, 1, True)} "
            f"| {pct('impulse_rel_error_vof')} | {u_cell} |")


def _filter_text(filter_hz, ref):
    """The paragraph above the impact tables: the filter, why its cut-off, the impulse window."""
    chosen = "the default" if filter_hz == filters.CUTOFF_HZ else f"set with --filter-hz; default {filters.CUTOFF_HZ:g} Hz"
    lines = [f"**Filter** ({chosen}): {filters.describe(filter_hz)}.",
             f"Why {filters.CUTOFF_HZ:g} Hz: {filters.REASON}. Raw = the series as the run wrote it (SPH: every "
             "time step, so its peak is mostly that of the ringing); filtered = after this filter. The rise time "
             f"is taken on the filtered series; the filter's own 10-90 % rise is {filters.step_rise_time(filter_hz) * 1e3:.1f} ms, "
             "so a faster rise reads as that.", ""]
    if ref is not None:
        lines.append(f"**Impulse**: every run's raw series integrated over one window per sensor, the reference's "
                     f"({ref.label}): from where its filtered series last rose through {metrics.IMPACT_THRESHOLD:.0%} "
                     f"of its filtered peak to {metrics.IMPACT_AFTER_S * 1e3:g} ms after that peak.")
    else:
        lines.append(f"**Impulse**: no reference, so each run integrates over its own window (from where its filtered "
                     f"series last rose through {metrics.IMPACT_THRESHOLD:.0%} of its peak to "
                     f"{metrics.IMPACT_AFTER_S * 1e3:g} ms after it): the impulses compare different windows.")
    return lines


def _reference_cut_notes(scene, entries, ref, result):
    """Where the filter lowers the reference's own peak noticeably, say so (the cut-off is then too low there)."""
    mine = next((e for e in entries if ref is not None and e["label"] == ref.label), None)
    if mine is None:
        return []
    cut = [(n, m["raw_to_filtered_ratio"]) for group in (mine["sensors"], mine["force"]) for n, m in group.items()
           if m.get("raw_to_filtered_ratio") and m["raw_to_filtered_ratio"] > REFERENCE_CUT_WARNING]
    if not cut:
        return []
    note = (f"{scene}: the filter lowers the reference's own peak on {', '.join(f'{n} (raw / filtered {r:.2f})' for n, r in cut)}: "
            "that impact is faster than the cut-off resolves; read its raw peak too.")
    result["notes"].append(note)
    return ["", f"Note: {note}"]


def _reference_band(ref, members, measurement, column, filter_hz=None):
    """The reference curve's pointwise GCI from its series (filtered when filter_hz), or None."""
    if ref is None or not members or len(members) < 2:
        return None

    def values_of(run):
        s = run.measurements.get(measurement)
        if s is None or column not in s.columns:
            return None
        return filters.lowpass(s.time, s[column], filter_hz) if filter_hz else (s.time, s[column])
    return uncertainty.curve_band(members, values_of, gci.FORMAL_ORDER.get(ref.method, 1.0))


def _band_text(ref, members):
    if ref is None:
        return "no reference, no band"
    if not members or len(members) < 2:
        return f"no band: {ref.label} is the only level of its series"
    return (f"grey band: {ref.label} +- its pointwise GCI from {', '.join(m.label for m in members)} "
            "(how: in the legend)")


def _finest_per_variant(runs):
    """The finest run of each model variant (shipped model first)."""
    out = {}
    for r in sorted(runs, key=lambda r: (r.variant or "", r.resolution_m)):
        out.setdefault(r.variant, r)
    return list(out.values())


def _vof_with_fields(runs, times, ref):
    """The VOF run to draw: the reference if it has fields at every snapshot time, else the finest with most."""
    import foam_fields
    best, best_n = None, -1
    for r in [ref] + [x for x in sorted(runs, key=lambda x: x.resolution_m) if x is not ref]:
        if r is None or r.method != "vof" or r.vof_case() is None:
            continue
        have = foam_fields.field_times(r.vof_case())
        n = sum(any(abs(h - t) < 1e-6 for h in have) for t in times)
        if n > best_n:
            best, best_n = r, n
        if n == len(times):
            break
    return best
