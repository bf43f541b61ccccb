# SPDX-License-Identifier: BSD-3-Clause
"""Numerical uncertainty of a campaign's compared quantities, and a validation verdict.

Each method's resolution series gets, per quantity, the grid-convergence index of gci.py; the
verdict compares the error with the combined uncertainty.

Validation (ASME V&V 20-2009 in spirit): E = S - D, S the series' finest run, D the reference (the finest
VOF run, or the lab record); u_val = sqrt(u_num^2 + u_ref^2). Convention (README): every u here is the
GCI itself, an expanded (~95 %) uncertainty, not divided by a coverage factor; the lab's is the record's
stated scatter, or a lower bound, or unknown. |E| <= u_val: "agree within uncertainty"; |E| > u_val:
"differ beyond uncertainty"; where a part of u_val is unknown (or only bounded below) and |E| exceeds
what is known, "undetermined".
"""
import math
import re

import numpy as np

from gci import (FORMAL_ORDER, FORMAL_ORDER_REASON, NEGLIGIBLE, P_MIN, SAFETY_FACTOR_THREE, SAFETY_FACTOR_TWO, _finite, grid_convergence, has_number,
                 observed_order)

AGREE = "agree within uncertainty"
DIFFER = "differ beyond uncertainty"
UNDETERMINED = "undetermined"


# --- validation verdict -------------------------------------------------------------------------

def verdict(E, parts):
    """ASME V&V 20-style verdict.

    E: the comparison error S - D (or a non-negative error norm), None if unknown.
    parts: list of (name, value, kind) with kind "known" (value is the uncertainty), "lower_bound"
    (the true one is at least value) or "unknown" (value ignored). Returns a dict with E, u_val (the
    root sum of squares of the known values; a lower bound where any part is not known), u_val_is_bound,
    ratio |E|/u_val, verdict and reason.
    """
    known = [(n, v) for n, v, k in parts if k == "known" and _finite(v)]
    bounded = [(n, v) for n, v, k in parts if k == "lower_bound" and _finite(v)]
    unknown = [n for n, v, k in parts if k == "unknown" or (k != "unknown" and not _finite(v))]
    u_val = math.sqrt(sum(v * v for _, v in known + bounded))
    exact = not bounded and not unknown
    out = {"E": E, "u_val": u_val, "u_val_is_bound": not exact, "ratio": None}
    if not _finite(E):
        return {**out, "verdict": UNDETERMINED, "reason": "no comparison value"}
    out["ratio"] = abs(E) / u_val if u_val > 0 else (0.0 if E == 0 else math.inf)
    if abs(E) <= u_val:
        reason = "|E| <= u_val" + ("" if exact else
                                  f", a lower bound ({', '.join(unknown + [n for n, _ in bounded])} not known "
                                  "can only widen it)")
        return {**out, "verdict": AGREE, "reason": reason}
    if exact:
        return {**out, "verdict": DIFFER, "reason": "|E| > u_val"}
    missing = ", ".join([f"{n} unknown" for n in unknown] + [f"{n} only bounded below" for n, _ in bounded])
    return {**out, "verdict": UNDETERMINED, "reason": f"|E| > the known part of u_val; {missing}"}


def numerical_part(name, u):
    """A verdict part from a grid-convergence result: known when it has a number, else unknown."""
    if has_number(u):
        return (name, u["gci"], "known")
    return (name, None, "unknown")


# --- lab records' own uncertainty ---------------------------------------------------------------

# What each record's README says about its scatter (the verdict's u_ref against the lab). None states the
# experiment's own scatter. Martin & Moyce's two transcriptions of table 2 differ by up to 0.02 in T:
# said in the source text, but not used as a number (it bounds neither the experiment nor our copy).
MM_TRANSCRIPTION_DT = 0.02


def lab_uncertainty(record, quantity):
    """(value, kind, source) of a lab record's uncertainty for a compared quantity ("rms" or "peak"),
    kind as in verdict(): unknown where the record's README states no scatter."""
    if record is None:
        return None, "unknown", "no lab record"
    if record.name.startswith("Martin & Moyce"):
        extra = ""
        if "T_per_s" in record.scales:
            t, x = np.asarray(record.time, float), np.asarray(record.value, float)
            slope = np.gradient(x, t)[np.asarray(record.selected, bool)]
            dx = MM_TRANSCRIPTION_DT / record.scales["T_per_s"] * float(np.mean(np.abs(slope)))
            extra = (f"; its two transcriptions of table 2 differ by up to {MM_TRANSCRIPTION_DT:g} in T "
                     f"({dx * 1e3:.1f} mm of front at the table's speed over the window), which is no bound on it")
        return None, "unknown", f"Martin & Moyce: the experiment's scatter is not stated (README){extra}"
    if record.name.startswith("Yeh & Petroff") and record.scales.get("peak"):
        peak = float(np.max(np.asarray(record.value, float)[np.asarray(record.selected, bool)]))
        return 0.10 * abs(peak), "lower_bound", ("Yeh & Petroff: digitised, its README states tolerances of "
                                                 "10-20 % for RMS and peak; 10 % of the lab peak taken as a lower bound")
    if record.name.startswith("Koshizuka & Oka"):
        return None, "unknown", "Koshizuka & Oka: digitised, its README suggests 5-10 % (no absolute scatter)"
    return None, "unknown", f"{record.name}: no scatter stated"


# --- series and quantities of a scene -----------------------------------------------------------

_RESOLUTION_TOKEN = re.compile(r"dx\d+(?:[.p]\d+)?mm|L\d+$|level_?\d+")


def folder_stem(path):
    """A run folder's name without its resolution token (sph_modern_dx4mm -> sph_modern_)."""
    return _RESOLUTION_TOKEN.sub("", path.name)


def series_of(runs):
    """Resolution series: runs grouped by method and model variant, fine to coarse. Where a group holds
    two runs at the same resolution it is split by folder name (resolution token removed); a part that
    still does is left out (returned in `ambiguous`). Returns (list of (name, runs), ambiguous names)."""
    groups = {}
    for r in runs:
        groups.setdefault((r.method, r.variant or ""), []).append(r)
    out, ambiguous = [], []
    for (method, variant), members in sorted(groups.items()):
        name = f"{method.upper()}{' ' + variant if variant else ''}"
        hs = [m.resolution_m for m in members]
        if len(set(hs)) == len(hs):
            out.append((name, sorted(members, key=lambda m: m.resolution_m)))
            continue
        parts = {}
        for m in members:
            parts.setdefault(folder_stem(m.path), []).append(m)
        for stem, ms in sorted(parts.items()):
            sub = f"{name} ({stem.strip('_') or stem})"
            if len({m.resolution_m for m in ms}) != len(ms):
                ambiguous.append(sub)
                continue
            out.append((sub, sorted(ms, key=lambda m: m.resolution_m)))
    return out, ambiguous


def get_path(entry, path):
    """The value at a '/'-separated path of a metrics.json run entry (None where absent)."""
    cur = entry
    for part in path.split("/"):
        if part.startswith("lab:"):   # the entry's lab comparison with that record
            labs = cur.get("lab") if isinstance(cur, dict) else None
            cur = next((l for l in labs or [] if l.get("record") == part[4:]), None)
        elif isinstance(cur, dict):
            cur = cur.get(part)
        else:
            return None
        if cur is None:
            return None
    return cur if _finite(cur) else None


PRESSURE_KEYS = ("filtered_peak_pa", "peak_pa", "impulse_pa_s", "filtered_impulse_pa_s")
FORCE_KEYS = ("filtered_peak", "peak", "impulse", "filtered_impulse")
FRONT_LAB = "front_rms_error_lab_m"
# For the speed plot's error bars only (errors against the reference: not for the reference's own series).
PLOT_ONLY = ("front_rms_error_vof_m", "pressure_filtered_peak_mean_abs_error_vof")


def quantity_paths(entries):
    """Every compared quantity present in a scene's run entries, as paths into an entry, in report order."""
    paths = [FRONT_LAB]
    sensors = sorted({s for e in entries for s in e["sensors"]}, key=lambda s: (len(s), s))
    paths += [f"sensors/{s}/{k}" for s in sensors for k in PRESSURE_KEYS]
    forces = sorted({s for e in entries for s in e["force"]})
    paths += [f"force/{s}/{k}" for s in forces for k in FORCE_KEYS]
    others = sorted({l["record"] for e in entries for l in e["lab"] if "shift_T" not in l})
    paths += [f"lab:{r}/{k}" for r in others for k in ("rms", "run_peak")]
    return paths


def _lab_record_for(path, records):
    if path == FRONT_LAB:
        return next((r for r in records if r.name.startswith("Martin & Moyce")), None), "rms"
    if path.startswith("lab:"):
        name, key = path[4:].split("/")
        return next((r for r in records if r.name == name), None), ("rms" if key == "rms" else "peak")
    return None, None


def scene_uncertainty(runs, entries, ref, records):
    """The `uncertainty` object of one scene (see compare/README.md): per series its runs, formal order and
    per quantity the fine-level grid-convergence result, per-level GCIs and the validation verdict."""
    by_label = {e["label"]: e for e in entries}
    series, ambiguous = series_of(runs)
    ref_series = next((s for s in series if ref is not None and ref in s[1]), None)
    out = {"series": {}, "ambiguous_series": ambiguous,
           "reference_series": ref_series[0] if ref_series else None}
    paths = quantity_paths(entries)
    scale = {path: max([abs(v) for v in (get_path(e, path) for e in entries) if v is not None] or [0.0])
             for path in paths + list(PLOT_ONLY)}
    for name, members in series:
        method = members[0].method
        p_f = FORMAL_ORDER.get(method, 1.0)
        es = [by_label[m.label] for m in members]
        q_out = {}
        is_ref_series = ref_series is not None and name == ref_series[0]
        for path in paths + ([] if is_ref_series else list(PLOT_ONLY)):
            vals = [get_path(e, path) for e in es]
            if all(v is None for v in vals):
                continue
            hs = [m.resolution_m for m in members]
            atol = NEGLIGIBLE * scale.get(path, 0.0)
            u = grid_convergence(hs, vals, p_f, atol)
            u["runs"] = [m.label for m, v in zip(members, vals) if v is not None]
            # per level: that run as the fine level of itself and its (one or two) next coarser runs
            u["per_level"] = {}
            for i, m in enumerate(members):
                if vals[i] is None:
                    continue
                lvl = grid_convergence(hs[i:], vals[i:], p_f, atol)
                u["per_level"][m.label] = {k: lvl[k] for k in ("flag", "order", "order_assumed", "gci", "gci_rel")}
            u["verdict"] = None
            q_out[path] = u
        out["series"][name] = {"method": method, "variant": members[0].variant, "formal_order": p_f,
                               "formal_order_reason": FORMAL_ORDER_REASON.get(method, ""),
                               "runs": [m.label for m in members], "h_m": [m.resolution_m for m in members],
                               "quantities": q_out}
    # verdicts
    for name, s in out["series"].items():
        finest = s["runs"][0]
        for path, u in s["quantities"].items():
            if path in PLOT_ONLY:
                continue
            S = get_path(by_label[finest], path)
            record, lab_kind = _lab_record_for(path, records)
            if record is not None or path == FRONT_LAB:
                u_ref, kind, source = lab_uncertainty(record, lab_kind)
                if path.endswith("run_peak"):
                    lab = next((l for l in by_label[finest]["lab"] if l["record"] == record.name), {})
                    D = lab.get("lab_peak")
                    E = S - D if _finite(S) and _finite(D) else None
                else:
                    D, E = 0.0, S   # an error norm against the lab: the comparison error is the norm itself
                against, ref_part = (record.name if record else "lab (no record)"), ("u_lab", u_ref, kind)
            elif ref is None or (ref_series is not None and name == ref_series[0]):
                continue
            else:
                D = get_path(by_label[ref.label], path)
                u_ref_res = out["series"][ref_series[0]]["quantities"].get(path) if ref_series else None
                E = S - D if _finite(S) and _finite(D) else None
                u_ref, kind = (u_ref_res["gci"], "known") if has_number(u_ref_res) else (None, "unknown")
                source = (f"{ref_series[0]} series: {u_ref_res['flag']}" if u_ref_res else "no reference series")
                against, ref_part = ref.label, ("u_ref", u_ref, kind)
            v = {"compared_with": against, "S": S, "D": D, "u_num": u["gci"], "u_ref": u_ref,
                 "u_ref_kind": kind, "u_ref_source": source, **verdict(E, [numerical_part("u_num", u), ref_part])}
            if u.get("gci_conservative") is not None:
                alt = verdict(E, [("u_num", u["gci_conservative"], "known"), ref_part])
                v["verdict_conservative"] = alt["verdict"]
                v["u_val_conservative"] = alt["u_val"]
            u["verdict"] = v
    return out


# --- bands around a reference curve ---------------------------------------------------------------

def curve_band(members, values_of, formal_order):
    """Pointwise GCI of a curve from a series (fine to coarse runs), on the finest run's times.

    values_of(run) -> (t, y) or None. With three or more levels: Fs = 1.25 with the median of the
    pointwise observed orders of the monotone points (Celik et al. 2008 use an average order for
    profiles); where none has one, or with two levels: Fs = 3 with the formal order. Returns
    (t, y_fine(t), gci(t), how) or None with fewer than two curves.
    """
    curves = [(m, values_of(m)) for m in members]
    curves = [(m, c) for m, c in curves if c is not None]
    if len(curves) < 2:
        return None
    t = np.asarray(curves[0][1][0], float)
    ys = [np.asarray(curves[0][1][1], float)] + [np.interp(t, np.asarray(c[0], float), np.asarray(c[1], float),
                                                           left=np.nan, right=np.nan) for _, c in curves[1:]]
    hs = [m.resolution_m for m, _ in curves]
    r21 = hs[1] / hs[0]
    d21 = np.abs(ys[1] - ys[0])
    fs, p, how = SAFETY_FACTOR_TWO, formal_order, f"Fs = {SAFETY_FACTOR_TWO:g}, formal order {formal_order:g} (two levels)"
    if len(curves) >= 3:
        r32 = hs[2] / hs[1]
        e21, e32 = ys[1] - ys[0], ys[2] - ys[1]
        ok = np.isfinite(e21) & np.isfinite(e32) & (e21 != 0) & (e32 * e21 > 0)
        orders = []
        for a, b in zip(e21[ok][::max(1, ok.sum() // 400)], e32[ok][::max(1, ok.sum() // 400)]):
            q = observed_order(r21, r32, a, b)
            if q is not None and q >= P_MIN:
                orders.append(q)
        if orders:
            fs, p = SAFETY_FACTOR_THREE, float(np.median(orders))
            how = f"Fs = {SAFETY_FACTOR_THREE:g}, median pointwise order {p:.2f} of {len(orders)} monotone points"
        else:
            how = f"Fs = {SAFETY_FACTOR_TWO:g}, formal order {formal_order:g} (no monotone point with an order)"
    return t, ys[0], fs * d21 / (r21 ** p - 1), how
