# SPDX-License-Identifier: BSD-3-Clause
"""Grid-convergence uncertainty (Celik et al. 2008, Roache's two-level GCI) and the validation verdict,
on made-up series with known answers and on metric values stored from a real campaign."""
import json
import math

import numpy as np
import pytest

import gci
import uncertainty as u
from conftest import DATA

# non-constant refinement ratios, as in the modern campaign: 2, 3, 4, 6 mm (r21 = 1.5, r32 = 4/3, 1.5)
H = [0.002, 0.003, 0.004, 0.006]


def exact(p, phi0=1.0, C=2.0e4, h=H):
    """phi(h) = phi0 + C h^p (C sized so that the differences are well above round-off)."""
    return [phi0 + C * x ** p for x in h]


@pytest.mark.parametrize("p", [2.0, 1.0])
def test_exact_order_is_recovered_with_the_exact_extrapolation(p):
    C = 2.0e4 if p == 2 else 50.0
    res = gci.grid_convergence(H, exact(p, C=C), formal_order=1.0)
    assert res["flag"] == gci.FLAG_THREE and not res["order_assumed"]
    assert res["order"] == pytest.approx(p, abs=1e-9)
    assert res["extrapolated"] == pytest.approx(1.0, abs=1e-9)
    assert res["h_m"] == H[:3] and res["r21"] == pytest.approx(1.5) and res["r32"] == pytest.approx(4 / 3)
    # GCI_fine = 1.25 |phi1 - phi2| / (r21^p - 1), and the true error of phi1 is |phi1 - phi0|
    phi = exact(p, C=C)
    assert res["gci"] == pytest.approx(1.25 * abs(phi[0] - phi[1]) / (1.5 ** p - 1), rel=1e-12)
    assert res["gci"] == pytest.approx(1.25 * abs(phi[0] - 1.0), rel=1e-9)
    assert res["gci_rel"] == pytest.approx(res["gci"] / phi[0], rel=1e-12)
    assert res["e_ext"] == pytest.approx(abs(phi[0] - 1.0), rel=1e-8)
    # the coarser triplet (3, 4, 6 mm) sees the same order
    assert res["coarser_orders"][0]["order"] == pytest.approx(p, abs=1e-9)


def test_celik_fixed_point_iteration_itself_settles_on_the_order():
    for p in (0.6, 1.0, 2.0, 3.5):
        for r21, r32 in ((1.5, 4 / 3), (4 / 3, 1.5), (2.0, 2.0)):
            R = gci._ratio_of_differences(p, r21, r32)
            assert gci.fixed_point_order(r21, r32, R) == pytest.approx(p, abs=1e-10)
    # far-apart ratios: the iteration need not contract; the bisection fallback still finds p
    R = gci._ratio_of_differences(2.0, 1.1, 3.0)
    assert gci.observed_order(1.1, 3.0, 1.0, R) == pytest.approx(2.0, abs=1e-10)


class _Run:
    def __init__(self, h):
        self.resolution_m = h


@pytest.mark.parametrize("p", [2.0, 1.0])
def test_a_curve_band_from_three_levels_recovers_the_order(p):
    # y_h(t) = sin(t) + C h^p (1 + t): every point monotone, of order p, on levels 2, 3, 4 mm with their
    # own time points; the band is Fs = 1.25 times |y_2mm - y_3mm| / (r21^p - 1), the finest run's error
    C = 2.0e4 if p == 2 else 50.0
    runs = [_Run(h) for h in H[:3]]
    times = {h: np.linspace(0.0, 1.0, 201 + 40 * k) for k, h in enumerate(H[:3])}
    curve = lambda h, t: np.sin(t) + C * h ** p * (1.0 + t)
    t, y, band, how = u.curve_band(runs, lambda m: (times[m.resolution_m], curve(m.resolution_m, times[m.resolution_m])), 1.0)
    assert np.array_equal(t, times[H[0]]) and np.array_equal(y, curve(H[0], t))
    assert f"median pointwise order {p:.2f}" in how
    y_3mm = np.interp(t, times[H[1]], curve(H[1], times[H[1]]))
    assert band == pytest.approx(1.25 * np.abs(y - y_3mm) / (1.5 ** p - 1), rel=1e-3)
    assert band == pytest.approx(1.25 * C * H[0] ** p * (1.0 + t), rel=2e-3)


def test_levels_in_any_order_and_missing_values_left_out():
    phi = exact(2.0)
    res = gci.grid_convergence(H[::-1], phi[::-1], 1.0)
    assert res["order"] == pytest.approx(2.0, abs=1e-9)
    res = gci.grid_convergence(H + [0.008], phi + [None], 1.0)
    assert res["order"] == pytest.approx(2.0, abs=1e-9) and res["all_h_m"] == H


def test_oscillating_series_is_flagged_without_a_number():
    res = gci.grid_convergence(H, [10.0, 11.0, 10.4, 10.9], 1.0)
    assert res["flag"] == gci.FLAG_OSCILLATORY
    assert res["gci"] is None and res["extrapolated"] is None and res["order"] is None
    assert not gci.has_number(res)


def test_divergent_series_are_flagged_without_a_number():
    # the differences grow as h shrinks
    res = gci.grid_convergence(H, [2.67, 2.02, 1.78, 1.55], 1.0)
    assert res["flag"] == gci.FLAG_DIVERGENT and res["gci"] is None and res["extrapolated"] is None
    # monotone and shrinking, but slower than order 0.5
    res = gci.grid_convergence(H, exact(0.3, C=10.0), 1.0)
    assert res["flag"] == gci.FLAG_DIVERGENT and res["order"] == pytest.approx(0.3, abs=1e-9) and res["gci"] is None


def test_two_levels_give_roaches_gci_with_the_formal_order():
    res = gci.grid_convergence([0.003, 0.006], [4308.0, 4344.0], formal_order=1.0)
    assert res["flag"] == gci.FLAG_TWO and res["order_assumed"] and res["order"] == 1.0
    assert res["safety_factor"] == 3.0
    assert res["gci"] == pytest.approx(3.0 * 36.0 / (2.0 - 1.0))
    assert res["extrapolated"] == pytest.approx(4308.0 - 36.0)
    res = gci.grid_convergence([0.004, 0.006], [1.0, 1.5], formal_order=2.0)
    assert res["gci"] == pytest.approx(3.0 * 0.5 / (1.5 ** 2 - 1))


def test_degenerate_series():
    assert gci.grid_convergence([0.004], [1.0], 1.0)["flag"] == gci.FLAG_SINGLE
    same = gci.grid_convergence(H, [0.0] * 4, 1.0)
    assert same["flag"] == gci.FLAG_NO_CHANGE and same["gci"] == 0.0 and same["gci_rel"] is None
    with pytest.raises(ValueError, match="same resolution"):
        gci.grid_convergence([0.004, 0.004], [1.0, 2.0], 1.0)


def test_caution_when_the_observed_order_far_exceeds_the_formal_one():
    res = gci.grid_convergence(H, exact(3.0, C=1e7), formal_order=1.0)
    assert res["flag"] == gci.FLAG_THREE and "optimistic" in res["note"]
    phi = exact(3.0, C=1e7)
    assert res["gci_conservative"] == pytest.approx(3.0 * abs(phi[1] - phi[0]) / (1.5 - 1))
    res = gci.grid_convergence(H, exact(1.5, C=500.0), formal_order=1.0)
    assert res["note"] == "" and "gci_conservative" not in res


def test_verdict_on_hand_made_numbers():
    v = u.verdict(0.10, [("u_num", 0.06, "known"), ("u_ref", 0.08, "known")])
    assert v["u_val"] == pytest.approx(0.10) and v["verdict"] == u.AGREE and not v["u_val_is_bound"]
    v = u.verdict(-0.11, [("u_num", 0.06, "known"), ("u_ref", 0.08, "known")])
    assert v["verdict"] == u.DIFFER and v["ratio"] == pytest.approx(1.1)
    # an unknown part can only widen u_val: agreement with the known part stands, a difference does not
    v = u.verdict(0.05, [("u_num", 0.06, "known"), ("u_lab", None, "unknown")])
    assert v["verdict"] == u.AGREE and v["u_val_is_bound"]
    v = u.verdict(0.5, [("u_num", 0.06, "known"), ("u_lab", None, "unknown")])
    assert v["verdict"] == u.UNDETERMINED and "u_lab unknown" in v["reason"]
    v = u.verdict(0.5, [("u_num", 0.06, "known"), ("u_lab", 0.03, "lower_bound")])
    assert v["verdict"] == u.UNDETERMINED and "bounded below" in v["reason"]
    assert v["u_val"] == pytest.approx(math.hypot(0.06, 0.03))
    assert u.verdict(None, [("u_num", 1.0, "known")])["verdict"] == u.UNDETERMINED
    # a series without a number (oscillatory) counts as unknown
    osc = gci.grid_convergence(H, [10.0, 11.0, 10.4, 10.9], 1.0)
    v = u.verdict(3.0, [u.numerical_part("u_num", osc), ("u_ref", 1.0, "known")])
    assert v["verdict"] == u.UNDETERMINED and "u_num unknown" in v["reason"]


def test_lab_uncertainty_is_what_the_records_readme_states():
    import lab_data
    rec = lab_data.martin_moyce_front(a=0.1461, x_max=0.292)
    value, kind, source = u.lab_uncertainty(rec, "rms")
    # no scatter stated for the experiment: unknown (the transcriptions' 0.02 in T is said, not used)
    assert value is None and kind == "unknown" and "not stated" in source and "0.02 in T" in source
    value, kind, _ = u.lab_uncertainty(lab_data.yeh_petroff_force(), "peak")
    assert kind == "lower_bound" and value == pytest.approx(0.1 * 33.1, rel=0.01)   # 10 % of the 33.1 N peak
    assert u.lab_uncertainty(None, "rms")[1] == "unknown"


def test_round_off_counts_as_no_change():
    res = gci.grid_convergence(H[:3], [1e-14, -2e-14, 3e-15], 1.0, atol=1e-9)
    assert res["flag"] == gci.FLAG_NO_CHANGE and res["gci"] == 0.0


def test_stored_campaign_values():
    """Metric values of results/modern_convergence (modern SPH 6/4/3/2 mm, VOF levels 1 and 2), stored
    in tests/data/modern_convergence_values.json with the flag each series gets: the flags, and the
    numbers satisfy Celik's (three SPH levels) and Roache's (two VOF levels) definitions."""
    stored = json.loads((DATA / "modern_convergence_values.json").read_text())
    for key, flag in stored["expected_flags"].items():
        method, q = key.split(" ", 1)
        runs = sorted((r for r in stored["runs"] if r["method"] == method), key=lambda r: r["resolution_m"])
        h = [r["resolution_m"] for r in runs]
        phi = [r["values"][q] for r in runs]
        res = gci.grid_convergence(h, phi, gci.FORMAL_ORDER[method])
        assert res["flag"] == flag, key
        if flag == gci.FLAG_THREE:
            r21, r32 = h[1] / h[0], h[2] / h[1]
            e21, e32, p = phi[1] - phi[0], phi[2] - phi[1], res["order"]
            assert r21 ** p * (r32 ** p - 1) / (r21 ** p - 1) == pytest.approx(e32 / e21, rel=1e-9), key
            assert res["extrapolated"] == pytest.approx((r21 ** p * phi[0] - phi[1]) / (r21 ** p - 1), rel=1e-12)
            assert res["gci"] == pytest.approx(1.25 * abs(e21) / (r21 ** p - 1), rel=1e-12)
        elif flag == gci.FLAG_TWO:
            assert res["gci"] == pytest.approx(3.0 * abs(phi[1] - phi[0]) / (h[1] / h[0] - 1), rel=1e-12)
        else:
            assert res["gci"] is None and res["extrapolated"] is None, key
    flags = set(stored["expected_flags"].values())
    assert {gci.FLAG_THREE, gci.FLAG_TWO, gci.FLAG_DIVERGENT, gci.FLAG_OSCILLATORY} <= flags
    # the SPH front error against Martin & Moyce grows with refinement (1.55, 1.78, 2.02, 2.67 mm)
    assert stored["expected_flags"]["sph front_rms_error_lab_m"] == gci.FLAG_DIVERGENT


def _scaled_copy(tmp_path, name, sample, h, factor, label):
    """A copy of a stored sample run at resolution h [m] whose pressures and forces are `factor` times
    the sample's (the filter and the integrals are linear: every peak and impulse scales by it too)."""
    import shutil
    import numpy as np
    out = tmp_path / name
    shutil.copytree(DATA / sample, out)
    info = json.loads((out / "run.json").read_text())
    info.update(resolution_m=h, resolution_label=label)
    (out / "run.json").write_text(json.dumps(info))
    for meas in ("pressure", "force"):
        path = out / "measurements" / f"{meas}.csv"
        header = path.read_text().splitlines()[0]
        data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
        data[:, 1:] *= factor
        np.savetxt(path, data, delimiter=",", header=header, comments="", fmt="%.17g")
    return out


def test_report_on_stored_samples_two_levels_are_flagged(tmp_path):
    """As `make demo` makes them: two SPH levels, one VOF level (the reference)."""
    import report
    runs = [_scaled_copy(tmp_path, "sph_dx6mm", "sph_sample", 0.006, 1.2, "dx = 6 mm"), DATA / "sph_sample",
            DATA / "vof_sample"]
    m = report.build(runs, tmp_path / "o")
    unc = m["uncertainty"]["dam_break_obstacle_2d"]
    assert unc["reference_series"] == "VOF" and set(unc["series"]) == {"SPH", "VOF"}
    sph = unc["series"]["SPH"]
    assert sph["runs"] == ["SPH dx = 4 mm", "SPH dx = 6 mm"] and sph["formal_order"] == 1.0
    q = sph["quantities"]["sensors/P1/filtered_peak_pa"]
    fine = next(e for e in m["runs"] if e["label"] == "SPH dx = 4 mm")["sensors"]["P1"]["filtered_peak_pa"]
    assert q["flag"] == gci.FLAG_TWO and q["order"] == 1.0 and q["order_assumed"] and q["safety_factor"] == 3.0
    assert q["gci"] == pytest.approx(3.0 * 0.2 * fine / (1.5 - 1), rel=1e-9)
    # the verdict against the reference, whose series is a single level: u_ref unknown
    v = q["verdict"]
    assert v["compared_with"] == "VOF level 1" and v["u_ref_kind"] == "unknown" and v["u_val_is_bound"]
    assert v["verdict"] in (u.AGREE, u.UNDETERMINED) and v["E"] == pytest.approx(v["S"] - v["D"])
    text = (tmp_path / "o" / "report.md").read_text()
    assert "### Numerical uncertainty and validation verdict" in text and "two levels, formal order assumed" in text
    assert "GCI filtered / raw peak / impulse" in text and "its GCI [mm]" in text
    assert "no band: VOF level 1 is the only level of its series" in text


def test_report_on_stored_samples_three_levels_recover_the_order(tmp_path):
    """Three SPH levels whose pressures and forces carry an exact second-order error (factor 1 + C h^2):
    every peak and impulse through the whole report gives p = 2 and the extrapolation to the sample's value."""
    import report
    C = 5.0e3
    runs = [_scaled_copy(tmp_path, f"sph_dx{h * 1e3:g}mm", "sph_sample", h, 1 + C * h * h, f"dx = {h * 1e3:g} mm")
            for h in (0.002, 0.003, 0.004)]
    vof2 = tmp_path / "vof_L2"
    import shutil
    shutil.copytree(DATA / "vof_sample", vof2)
    info = json.loads((vof2 / "run.json").read_text())
    info.update(level=2, resolution_m=0.003, resolution_label="level 2")
    (vof2 / "run.json").write_text(json.dumps(info))
    m = report.build(runs + [DATA / "vof_sample", vof2], tmp_path / "o")
    unc = m["uncertainty"]["dam_break_obstacle_2d"]
    fine = next(e for e in m["runs"] if e["label"] == "SPH dx = 2 mm")
    sph = unc["series"]["SPH"]["quantities"]
    checked = 0
    for s in ("P1", "P2", "P3"):
        for k in ("filtered_peak_pa", "peak_pa"):
            q = sph[f"sensors/{s}/{k}"]
            assert q["flag"] == gci.FLAG_THREE and q["order"] == pytest.approx(2.0, abs=1e-6), (s, k)
            assert q["extrapolated"] == pytest.approx(fine["sensors"][s][k] / (1 + C * 0.002 ** 2), rel=1e-9)
            checked += 1
    assert sph["force/Fx/filtered_peak"]["order"] == pytest.approx(2.0, abs=1e-6)
    # the VOF series (two copies of one run) does not change: GCI 0, and the SPH verdicts use it
    assert unc["series"]["VOF"]["quantities"]["sensors/P1/filtered_peak_pa"]["flag"] == gci.FLAG_NO_CHANGE
    v = sph["sensors/P1/filtered_peak_pa"]["verdict"]
    assert v["compared_with"] == "VOF level 2" and v["u_ref"] == 0.0 and not v["u_val_is_bound"]
    assert v["verdict"] == (u.AGREE if abs(v["E"]) <= v["u_val"] else u.DIFFER)
    assert checked == 6
    json.dumps(m, allow_nan=False)   # strict JSON


def test_quantity_paths_reach_into_a_run_entry():
    entry = {"front_rms_error_lab_m": 0.002, "sensors": {"P1": {"filtered_peak_pa": 4300.0, "peak_pa": None}},
             "force": {"Fx": {"filtered_peak": 180.0}},
             "lab": [{"record": "Yeh & Petroff force (Raad & Bidoae 2005 Fig. 18)", "rms": 8.0, "run_peak": 90.0}]}
    assert u.get_path(entry, "front_rms_error_lab_m") == 0.002
    assert u.get_path(entry, "sensors/P1/filtered_peak_pa") == 4300.0
    assert u.get_path(entry, "sensors/P1/peak_pa") is None and u.get_path(entry, "sensors/P9/peak_pa") is None
    assert u.get_path(entry, "force/Fx/filtered_peak") == 180.0
    assert u.get_path(entry, "lab:Yeh & Petroff force (Raad & Bidoae 2005 Fig. 18)/rms") == 8.0
    assert u.get_path(entry, "lab:no such record/rms") is None
    paths = u.quantity_paths([{**entry, "lab": [{**entry["lab"][0]}]}])
    assert paths[0] == u.FRONT_LAB and "sensors/P1/impulse_pa_s" in paths and "force/Fx/filtered_impulse" in paths
    assert "lab:Yeh & Petroff force (Raad & Bidoae 2005 Fig. 18)/run_peak" in paths
