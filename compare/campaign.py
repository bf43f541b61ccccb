# SPDX-License-Identifier: BSD-3-Clause
"""A campaign: run the SPH scene (and its model variants) at several spacings and interFoam at its
levels, then report.

Every run writes one results folder OUT/runs/<name>/ (docs/results-layout.md) and logs to
OUT/logs/<name>.log; compare's report (report.build) then writes OUT/report.md, metrics.json, plots.
A variant runs scenes/<scene>_<variant>.toml (e.g. dam_break_obstacle_2d_modern.toml); a preset
that names one refuses to start when that file is missing. Only the finest SPH run of each
variant writes particles (the snapshots); the others run with --no-particles.
"""
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import filters
import report

ROOT = Path(__file__).resolve().parents[1]
SURGE = ROOT / "build" / "sph" / "surge"
VOF_RUN = ROOT / "validation" / "openfoam_cases" / "run"
SCENES = ROOT / "scenes"
BASELINE = "baseline"   # the scene file as shipped, scenes/<scene>.toml

# SPH spacings [m] per model variant, VOF levels. demo: several minutes on 2 cores (per SPH variant
# ~1 + ~2 min, VOF ~15 s + ~2 min); full: hours (VOF level 4 ~30 min on 2 ranks, SPH 2 mm ~15 min each).
PRESETS = {
    "demo": {"sph": {BASELINE: (0.006, 0.004), "modern": (0.006, 0.004)}, "vof_levels": (1, 2)},
    "full": {"sph": {BASELINE: (0.008, 0.006, 0.004, 0.002), "modern": (0.006, 0.004, 0.003, 0.002)},
             "vof_levels": (1, 2, 4)},
    "modern_convergence": {"sph": {"modern": (0.006, 0.004, 0.003, 0.002)}, "vof_levels": (1, 2)},
}


@dataclass
class Job:
    name: str
    command: list


def scene_file(scene, variant, scenes=None):
    """scenes/<scene>.toml, or scenes/<scene>_<variant>.toml for a variant (scenes: default SCENES)."""
    return Path(scenes or SCENES) / (f"{scene}.toml" if variant == BASELINE else f"{scene}_{variant}.toml")


def jobs(preset, scene, out, vof_parallel=1, scenes=None):
    """The runs of a preset: SPH per variant (coarse to fine), then VOF; output folders under out/runs/.

    FileNotFoundError naming the scene file when a variant's file does not exist.
    """
    p = PRESETS[preset]
    out_runs = Path(out) / "runs"
    result = []
    for variant, spacings in p["sph"].items():
        path = scene_file(scene, variant, scenes)
        if not path.is_file():
            raise FileNotFoundError(f"preset {preset!r} runs the {variant} model of {scene}, but {path} does not exist")
        prefix = "sph" if variant == BASELINE else f"sph_{variant}"
        for dx in spacings:
            name = f"{prefix}_dx{dx * 1e3:g}mm"
            cmd = [str(SURGE), "run", str(path), "--output", str(out_runs / name),
                   "--set", f"particle_spacing={dx:g}"]
            if dx != min(spacings):
                cmd.append("--no-particles")  # only the finest run of a variant feeds the snapshots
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


def run_campaign(preset, scene, out, overwrite=False, vof_parallel=1, dry_run=False, echo=print,
                 filter_hz=filters.CUTOFF_HZ):
    """Run the preset's jobs one after another, then build the report; returns the metrics dict.

    Everything that can be refused (the cut-off, a missing scene file) is refused before any run.
    """
    filter_hz = filters.check_cutoff(filter_hz)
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
    return report.build([out / "runs" / j.name for j in todo], out, filter_hz)
