# SPDX-License-Identifier: BSD-3-Clause
"""Agreement of two runs of the same scene, one the reference (the CPU engine), the other a candidate
(the device pipeline, another precision): `python3 compare/agreement.py REF RUN [--label L]`.

Prints CSV rows `label,measurement,quantity,metric,value,unit`:
  - every column of every measurements CSV both runs have, on the reference's sample times:
    max |run - ref| / max |ref| (`max_relative`; a column that is 0 throughout in both gives 0);
  - the surge front: max |run - ref| [m] (`max_abs`) and the RMS of run - ref over the reference's
    times (`rms_abs`, as compare/metrics.py measures a front against VOF's); the front is a maximum
    over particles and jumps when one joins, so its max difference is one sample's jump;
  - P1-P3 (pressure.csv): the filtered peak's relative difference (metrics.pulse_metrics, the same
    low-pass filter the comparison uses), `filtered_peak_relative`.
Runs with different sample times (another time step) are compared at the reference's times by
linear interpolation, and say so in `metric`.
"""
import argparse
import sys
from pathlib import Path

import numpy as np

import metrics
from results_reader import read_measurement

PEAK_SENSORS = ("P1", "P2", "P3")


def on_times(series, quantity, t):
    """series[quantity] at times t (interpolated unless the times are the series' own)."""
    if series.time.shape == t.shape and np.array_equal(series.time, t):
        return series[quantity], True
    return np.interp(t, series.time, series[quantity]), False


def rows(ref_dir, run_dir):
    """(measurement, quantity, metric, value, unit) for every shared column, and the peak rows."""
    out = []
    ref_m, run_m = Path(ref_dir) / "measurements", Path(run_dir) / "measurements"
    for ref_csv in sorted(ref_m.glob("*.csv")):
        run_csv = run_m / ref_csv.name
        if not run_csv.exists():
            out.append((ref_csv.stem, "-", "missing", float("nan"), "-"))
            continue
        ref, run = read_measurement(ref_csv), read_measurement(run_csv)
        for q in ref.columns:
            if q not in run.columns:
                out.append((ref.name, q, "missing", float("nan"), "-"))
                continue
            a = np.nan_to_num(ref[q])
            b, same_times = on_times(run, q, ref.time)
            b = np.nan_to_num(b)
            scale = float(np.max(np.abs(a))) if a.size else 0.0
            diff = float(np.max(np.abs(b - a))) if a.size else 0.0
            tag = "" if same_times else "_interpolated"
            if ref.name == "surge_front":
                out.append((ref.name, q, "max_abs" + tag, diff, ref.units[q]))
                rms = float(np.sqrt(np.mean((b - a) ** 2))) if a.size else 0.0
                out.append((ref.name, q, "rms_abs" + tag, rms, ref.units[q]))
            out.append((ref.name, q, "max_relative" + tag, diff / scale if scale > 0 else (0.0 if diff == 0 else float("inf")), "-"))
            if ref.name == "pressure" and q in PEAK_SENSORS:
                pa, pb = metrics.pulse_metrics(ref.time, ref[q]), metrics.pulse_metrics(run.time, run[q])
                value = metrics.relative(pb["filtered_peak"], pa["filtered_peak"]) if pa and pb else None
                out.append((ref.name, q, "filtered_peak_relative", float("nan") if value is None else value, "-"))
    return out


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("reference", help="the reference run's folder (results layout)")
    p.add_argument("run", help="the run to compare with it")
    p.add_argument("--label", default="", help="first field of every row")
    p.add_argument("--header", action="store_true", help="print the header row first")
    a = p.parse_args(argv)
    if a.header:
        print("label,measurement,quantity,metric,value,unit")
    for m, q, metric, value, unit in rows(a.reference, a.run):
        print(f"{a.label},{m},{q},{metric},{value:.6g},{unit}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
