# SPDX-License-Identifier: BSD-3-Clause
"""The comparison plots (PNG). Every legend names method and resolution; axes carry units.

Styles: SPH solid, VOF dashed, the reference VOF run thick, lab data black markers.
"""
import matplotlib
matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import filters  # noqa: E402

DPI = 110


def _style(run, ref):
    return {"ls": "-" if run.method == "sph" else "--", "lw": 2.2 if run is ref else 1.2,
            "label": run.label + (" (reference)" if run is ref else "")}


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def _band(ax, band, label):
    """Shade y +- gci of band = (t, y, gci) (the reference curve's pointwise GCI)."""
    t, y, g = (np.asarray(a, float) for a in band[:3])
    ax.fill_between(t, y - g, y + g, color="0.5", alpha=0.3, lw=0, label=label, zorder=0)


def front(runs, ref, records, lab_fits, path, band=None):
    """x_front [m] vs t [s], and Martin & Moyce's Z vs T with each run's fitted shift dT.

    lab_fits: {run label: metrics.lab_error dict} for the Martin & Moyce record (may be empty).
    band: (t, x_ref, gci, how) to shade around the reference curve (uncertainty.curve_band), or None.
    """
    mm = next((r for r in records if "T_per_s" in r.scales), None)
    fig, axes = plt.subplots(1, 2 if mm else 1, figsize=(12 if mm else 6.5, 4.6), squeeze=False)
    ax = axes[0, 0]
    for run in runs:
        s = run.measurements.get("surge_front")
        if s is not None:
            ax.plot(s.time, s["x_front"], **_style(run, ref))
    for rec in records:
        fit = lab_fits.get(ref.label) if ref is not None else None
        shift = fit["shift_s"] if fit else 0.0
        how = f"shifted by {-shift * 1e3:+.0f} ms (fit to {ref.label})" if fit else "lab clock"
        ax.plot(rec.time - shift, rec.value, "ko", ms=4, mfc="none", label=f"{rec.name}, {how}")
    if band is not None:
        # the axes keep the curves' span: where the levels' front jumps at different times the
        # pointwise GCI is as large as the jump, and is clipped
        ax.set_autoscale_on(False)
        _band(ax, band, f"reference ± GCI ({band[3]}), clipped to the axes")
    ax.set_xlabel("t [s] (0 = release)")
    ax.set_ylabel("x_front [m]")
    ax.set_title("Surge front")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    if mm:
        a, rate = mm.scales["a"], mm.scales["T_per_s"]
        ax = axes[0, 1]
        for run in runs:
            s = run.measurements.get("surge_front")
            fit = lab_fits.get(run.label)
            if s is None:
                continue
            dT = fit["shift_T"] if fit else 0.0
            st = _style(run, ref)
            st["label"] += f", dT = {dT:+.3f}"
            keep = s.time * rate + dT <= 4.0
            ax.plot(s.time[keep] * rate + dT, s["x_front"][keep] / a, **st)
        ax.plot(mm.time * rate, mm.value / a, "ko", ms=4, mfc="none", label=mm.name)
        ax.plot(mm.time[mm.selected] * rate, mm.value[mm.selected] / a, "ko", ms=5,
                label="points in the error window")
        ax.set_xlabel("T = (t + shift) sqrt(2g/a) [-]")
        ax.set_ylabel("Z = x_front / a [-]")
        ax.set_title(f"Martin & Moyce variables (a = {a:g} m), one fitted shift per run")
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    return _save(fig, path)


def columns(runs, ref, measurement, path, ylabel, title, filter_hz=None, t_max=None, bands=None):
    """One panel per column of a measurement (pressure sensors, force components) vs t [s].

    filter_hz: draw each run filtered (filters.lowpass, in the run's style) over its raw series
    (thin, light, same colour); the y axis then spans the filtered series and clips the raw ringing.
    bands: {column: (t, y_ref, gci, how)}, shaded around the reference's curve (uncertainty.curve_band).
    """
    names = []
    for run in runs:
        s = run.measurements.get(measurement)
        names += [n for n in (s.columns if s else []) if n not in names]
    if not names:
        return None
    ncol = min(3, len(names))
    nrow = (len(names) + ncol - 1) // ncol
    fig, axes = plt.subplots(nrow, ncol, figsize=(4.8 * ncol, 3.4 * nrow), squeeze=False)
    for i, name in enumerate(names):
        ax = axes[i // ncol, i % ncol]
        lo, hi, clipped = np.inf, -np.inf, False
        if bands and bands.get(name) is not None:
            _band(ax, bands[name], f"reference ± GCI ({bands[name][3]})")
        for c, run in enumerate(runs):
            s = run.measurements.get(measurement)
            if s is None or name not in s.columns:
                continue
            style = {**_style(run, ref), "color": f"C{c % 10}"}
            if filter_hz is None:
                ax.plot(s.time, s[name], **style)
                continue
            ax.plot(s.time, s[name], color=style["color"], lw=0.5, alpha=0.35)
            tf, yf = filters.lowpass(s.time, s[name], filter_hz)
            ax.plot(tf, yf, **style)
            lo, hi = min(lo, np.min(yf)), max(hi, np.max(yf))
            raw = s[name][np.isfinite(s[name])]
            clipped = clipped or (raw.size > 0 and (raw.min() < lo or raw.max() > hi))
        unit = next(r.measurements[measurement].units[name] for r in runs
                    if measurement in r.measurements and name in r.measurements[measurement].columns)
        ax.set_title(f"{title} {name}" + (f", {filter_hz:g} Hz low-pass over raw" if filter_hz else ""), fontsize=9)
        if filter_hz is not None and np.isfinite(hi) and hi > lo:
            span = hi - lo
            ax.set_ylim(lo - 0.15 * span, hi + 0.3 * span)
            if clipped:
                ax.text(0.99, 0.97, "raw clipped", transform=ax.transAxes, ha="right", va="top", fontsize=7)
        ax.set_xlabel("t [s]")
        ax.set_ylabel(f"{ylabel} [{unit}]")
        if t_max:
            ax.set_xlim(0, t_max)
        ax.grid(alpha=0.3)
        if i == 0:
            ax.legend(fontsize=7)
    for j in range(len(names), nrow * ncol):
        axes[j // ncol, j % ncol].axis("off")
    return _save(fig, path)


def spectrum(runs, ref, filter_hz, path):
    """Amplitude spectrum (log-log) of one sensor per run over the whole record, cut-off drawn.

    The sensor: P1 (else the first pressure sensor; force Fx when there is none). Returns
    (path, "what was drawn") or (None, None) when no run has it.
    """
    for measurement, prefer in (("pressure", "P1"), ("force", "Fx")):
        names = [n for r in runs if measurement in r.measurements for n in r.measurements[measurement].columns]
        if names:
            name = prefer if prefer in names else names[0]
            break
    else:
        return None, None
    fig, ax = plt.subplots(figsize=(7.5, 4.6))
    unit = None
    for c, run in enumerate(runs):
        s = run.measurements.get(measurement)
        if s is None or name not in s.columns:
            continue
        unit = s.units[name]
        f, a = filters.amplitude_spectrum(s.time, s[name])
        keep = a > 0
        ax.loglog(f[keep], a[keep], **{**_style(run, ref), "lw": 0.9 if run is not ref else 1.6, "color": f"C{c % 10}"})
    ax.axvline(filter_hz, color="k", ls="--", lw=1, label=f"filter cut-off {filter_hz:g} Hz")
    ax.set_xlabel("f [Hz]")
    ax.set_ylabel(f"amplitude [{unit}]")
    ax.set_title(f"{measurement} {name}: amplitude spectrum, whole record (uniformly resampled, Hann window)", fontsize=9)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    return _save(fig, path), f"{measurement} {name}"


def pareto_front(points):
    """Indices of the non-dominated (wall time, error) points: no other run is faster and better."""
    order = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1]))
    front, best = [], np.inf
    for i in order:
        if points[i][1] < best:
            front.append(i)
            best = points[i][1]
    return front


def speed_error_points(entries, key, scale):
    """The (wall time [s], error * scale, entry) points of one panel: (completed, stopped early).

    A run that stopped before its end time (status "unstable" or "interrupted") has only a partial wall
    time and the errors of a partial record, so it is drawn apart and kept off the Pareto front."""
    pts = [(e["wall_s"], e[key] * scale, e) for e in entries
           if e.get("wall_s") and e.get(key) is not None and not ("vof" in key and e["label"] == e["reference"])]
    done = [p for p in pts if p[2].get("status", "completed") == "completed"]
    return done, [p for p in pts if p[2].get("status", "completed") != "completed"]


def speed_vs_error(entries, path, errors=None):
    """Wall time [s] (log) vs front error [m] and vs the mean |filtered peak error| of the pressure
    sensors, one marker per run, Pareto front per error measure over the completed runs.

    entries: metrics.json run entries. Runs without a value for an error are left out of that panel;
    the reference is left out of the panels against itself. errors: {run label: {key: GCI or None}},
    drawn as error bars (+- GCI, the key's unit); a run whose series gives no number is marked open.
    A run that stopped early is a red cross labelled with its status and end time.
    """
    errors = errors or {}
    panels = [("front_rms_error_lab_m", "front RMS error vs Martin & Moyce [m]", 1.0),
              ("front_rms_error_vof_m", "front RMS error vs finest VOF [m]", 1.0),
              ("pressure_filtered_peak_mean_abs_error_vof",
               "mean |filtered peak error| P1-P3 vs finest VOF [%]", 100.0)]
    fig, axes = plt.subplots(1, 3, figsize=(17, 4.6))
    for ax, (key, ylabel, scale) in zip(axes, panels):
        pts, stopped = speed_error_points(entries, key, scale)
        for w, err, e in stopped:
            end = e.get("end_time_s")
            ax.plot(w, err, "x", color="tab:red", ms=8, mew=2,
                    label=f"{e['label']} ({e['status']} at t = {end:.3g} s)" if end is not None else f"{e['label']} ({e['status']})")
            ax.annotate(e["label"], (w, err), fontsize=7, xytext=(4, 4), textcoords="offset points")
        for w, err, e in pts:
            gci = errors.get(e["label"], {}).get(key)
            marker = "o" if e["method"] == "sph" else "s"
            if gci is not None:
                ax.errorbar(w, err, yerr=gci * scale, fmt=marker, ms=7, capsize=3, label=e["label"])
            else:
                ax.plot(w, err, marker, ms=7, mfc="none", label=e["label"] + " (no GCI)")
            ax.annotate(e["label"], (w, err), fontsize=7, xytext=(4, 4), textcoords="offset points")
        if any(errors.get(e["label"], {}).get(key) is not None for _, _, e in pts):
            # the axis spans the markers; longer bars (two-level GCIs are 6 |difference| at r = 1.5) are clipped
            top = max(p[1] for p in pts)
            bars_top = max(p[1] + (errors.get(p[2]["label"], {}).get(key) or 0) * scale for p in pts)
            bars_low = min(p[1] - (errors.get(p[2]["label"], {}).get(key) or 0) * scale for p in pts)
            if bars_top > 1.4 * top or bars_low < 0:
                ax.set_ylim(0, 1.4 * top)
                ax.text(0.01, 0.99, "error bars clipped", transform=ax.transAxes, ha="left", va="top", fontsize=7)
        idx = pareto_front([(p[0], p[1]) for p in pts])
        if idx:
            ax.step([pts[i][0] for i in idx], [pts[i][1] for i in idx], "k:", where="post",
                    label="Pareto front")
        else:
            ax.text(0.5, 0.5, "no run with this error", transform=ax.transAxes, ha="center", fontsize=8)
        ax.set_xscale("log")
        ax.set_xlabel("wall time [s] (log)")
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3, which="both")
        if pts or stopped:
            ax.legend(fontsize=7)
    return _save(fig, path)
