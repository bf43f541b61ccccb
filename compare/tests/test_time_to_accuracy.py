# SPDX-License-Identifier: BSD-3-Clause
"""compare/time_to_accuracy.py: the cheapest run that meets each criterion, and none where none does."""
import math

import time_to_accuracy as tta


def sph(label, wall, front, p=(0.0, 0.0, 0.0), threads=2):
    return {"method": "sph", "label": label, "wall_s": wall, "threads": threads, "front_rms_error_lab_m": front,
            "sensors": {s: {"filtered_peak_rel_error_vof": e} for s, e in zip(("P1", "P2", "P3"), p)}}


def vof(label, wall, front):
    return {"method": "vof", "label": label, "wall_s": wall, "threads": 1, "front_rms_error_lab_m": front,
            "sensors": {s: {"filtered_peak_rel_error_vof": 0.0} for s in ("P1", "P2", "P3")}}


LEVELS = {"VOF level 1": 1, "VOF level 2": 2}


def rows_of(entries):
    return {r["criterion"]: r for r in tta.time_to_accuracy(entries, LEVELS)}


def test_cheapest_run_meeting_the_front_target_wins():
    entries = [vof("VOF level 1", 10.0, 0.001), vof("VOF level 2", 100.0, 0.002),
               sph("coarse", 5.0, 0.003), sph("mid", 20.0, 0.0019), sph("fine", 80.0, 0.0005)]
    front = rows_of(entries)["front"]
    assert front["vof_run"] == "VOF level 2"  # the yardstick is level 2, not the most accurate VOF run
    assert front["sph_run"] == "mid"          # 'fine' is better but dearer; 'coarse' misses the target
    assert math.isclose(front["speedup"], 5.0)
    assert math.isclose(front["speedup_core_s"], 100.0 / 40.0)
    assert front["best_sph_run"] == "fine"


def test_pressure_needs_every_sensor_within_tolerance():
    entries = [vof("VOF level 2", 100.0, 0.002),
               sph("one sensor off", 5.0, 0.001, (0.05, -0.20, 0.0)), sph("all within", 50.0, 0.001, (0.1, -0.14, 0.02))]
    p = rows_of(entries)["pressure"]
    assert p["sph_run"] == "all within"
    assert math.isclose(p["sph_error"], 0.14)


def test_no_run_meeting_a_criterion_gives_no_ratio():
    entries = [vof("VOF level 2", 100.0, 0.002), sph("a", 5.0, 0.004, (0.8, 0.5, 0.3)), sph("b", 9.0, 0.003, (0.6, 0.2, 0.9))]
    r = rows_of(entries)
    for row in r.values():
        assert row["sph_run"] is None and row["speedup"] is None
    assert r["front"]["best_sph_run"] == "b"
    assert r["pressure"]["best_sph_run"] == "a" and math.isclose(r["pressure"]["best_sph_error"], 0.8)  # worst sensor
    assert "none of the runs" in "\n".join(tta.markdown(list(r.values())))


def test_a_run_without_a_number_is_not_a_candidate():
    entries = [vof("VOF level 2", 100.0, 0.002), sph("no front", 1.0, None), sph("nan front", 2.0, float("nan")),
               sph("missing sensor", 0.5, 0.001), sph("nan sensor", 0.7, 0.001, (0.0, float("nan"), 0.0))]
    del entries[-2]["sensors"]["P3"]
    r = rows_of(entries)
    assert r["front"]["sph_run"] == "missing sensor"  # the cheapest with a front error
    assert r["pressure"]["sph_run"] == "no front"      # the cheapest with all three sensors


def test_without_the_vof_level_there_are_no_rows():
    assert tta.time_to_accuracy([vof("VOF level 1", 10.0, 0.001), sph("a", 1.0, 0.0)], LEVELS) == []


def test_a_run_that_stopped_early_is_not_a_candidate():
    stopped = sph("stopped", 1.0, 0.0001, (0.0, 0.0, 0.0))
    stopped["status"] = "unstable"
    done = sph("done", 50.0, 0.001, (0.1, 0.1, 0.1))
    done["status"] = "completed"
    r = rows_of([vof("VOF level 2", 100.0, 0.002), stopped, done])
    assert r["front"]["sph_run"] == "done" and r["pressure"]["sph_run"] == "done"
    assert r["front"]["best_sph_run"] == "done"  # nor the best: its errors cover part of the run
