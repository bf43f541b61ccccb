# SPDX-License-Identifier: BSD-3-Clause
"""A campaign: run the SPH scene at several spacings and interFoam at its levels, then report.

Every run writes one results folder OUT/runs/<name>/ (docs/results-layout.md) and logs to
OUT/logs/<name>.log; compare's report (report.build) then writes OUT/report.md, metrics.json, plots.
Only the finest SPH run writes particles (the snapshots); the others run with --no-particles.
"""
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import report

ROOT = Path(__file__).resolve().parents[1]
SURGE = ROOT / "build" / "sph" / "surge"
VOF_RUN = ROOT / "validation" / "openfoam_cases" / "run"

# spacings [m] and VOF levels; demo: a few minutes on 2 cores (SPH ~1 + ~2 min, VOF ~15 s + ~2 min)
PRESETS = {
    "demo": {"sph_dx": (0.006, 0.004), "vof_levels": (1, 2)},
    "full": {"sph_dx": (0.008, 0.006, 0.004, 0.002), "vof_levels": (1, 2, 4)},
}


@dataclass
class Job:
    name: str
    command: list


def jobs(preset, scene, out, vof_parallel=1):
    """The runs of a preset, finest SPH last-but-VOF; output folders under out/runs/."""
    p = PRESETS[preset]
    finest = min(p["sph_dx"])
    out_runs = Path(out) / "runs"
    scene_file = ROOT / "scenes" / f"{scene}.toml"
    result = []
    for dx in p["sph_dx"]:
        name = f"sph_dx{dx * 1e3:g}mm"
        cmd = [str(SURGE), "run", str(scene_file), "--output", str(out_runs / name),
               "--set", f"particle_spacing={dx:g}"]
        if dx != finest:
            cmd.append("--no-particles")  # only the finest run feeds the snapshots
        result.append(Job(name, cmd))
    for level in p["vof_levels"]:
        name = f"vof_L{level}"
        cmd = [sys.executable, str(VOF_RUN), scene, "--level", str(level), "--output", str(out_runs / name)]
        if vof_parallel > 1 and level >= 4:
            cmd += ["--parallel", str(vof_parallel)]  # level 4 takes ~30 min even on 2 ranks
        result.append(Job(name, cmd))
    return result


def prepare_output(out, overwrite):
    """Refuse a non-empty out unless overwrite (then empty it); never the repository or above it."""
    out = Path(out).resolve()
    if out == ROOT or out in ROOT.parents:
        raise ValueError(f"refusing to use {out}: it is or holds the repository")
    if out.exists() and any(out.iterdir()):
        if not overwrite:
            raise ValueError(f"{out} is not empty (use --overwrite)")
        shutil.rmtree(out)
    (out / "logs").mkdir(parents=True)
    (out / "runs").mkdir()
    return out


def run_campaign(preset, scene, out, overwrite=False, vof_parallel=1, dry_run=False, echo=print):
    """Run the preset's jobs one after another, then build the report; returns the metrics dict."""
    todo = jobs(preset, scene, out, vof_parallel)
    if dry_run:
        for j in todo:
            echo(" ".join(j.command))
        return None
    for exe in (SURGE, VOF_RUN):
        if not exe.exists():
            raise FileNotFoundError(f"{exe} not found (build surge with `make build`)")
    out = prepare_output(out, overwrite)
    for j in todo:
        log = out / "logs" / f"{j.name}.log"
        echo(f"[{time.strftime('%H:%M:%S')}] {j.name}: {' '.join(j.command)} (log {log})")
        with open(log, "w") as f:
            rc = subprocess.call(j.command, stdout=f, stderr=subprocess.STDOUT, cwd=ROOT)
        if rc != 0:
            raise RuntimeError(f"{j.name} failed (exit {rc}); see {log}")
    return report.build([out / "runs" / j.name for j in todo], out)
