# SPDX-License-Identifier: BSD-3-Clause
"""A campaign: run the SPH scene (and its model variants) at several spacings and interFoam at its
levels, then report.

Every run writes one results folder OUT/runs/<name>/ (docs/results-layout.md) and logs to
OUT/logs/<name>.log; compare's report (report.build) then writes OUT/report.md, metrics.json, plots.
A variant runs scenes/<scene>_<variant>.toml (e.g. dam_break_obstacle_2d_modern.toml); a preset
that names one refuses to start when that file is missing. Only the finest SPH run of each
variant writes particles (the snapshots); the others run with --no-particles.

jobs() is the one table of a preset's runs. The runs themselves are the Snakemake workflow
compare/workflow/Snakefile, which imports jobs() (so this module imports nothing outside the standard
library at its top: the workflow's Python, .venv/, has no matplotlib) and runs each job through
compare/workflow/run_job.py; run_campaign() starts it, locally or with a cluster profile.
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SURGE = ROOT / "build" / "sph" / "surge"
VOF_CASES = ROOT / "validation" / "openfoam_cases"
VOF_RUN = VOF_CASES / "run"
SCENES = ROOT / "scenes"
BASELINE = "baseline"   # the scene file as shipped, scenes/<scene>.toml
PYTHON = "/usr/bin/python3"   # the comparison's and the VOF runner's Python (Debian's numpy, matplotlib, vtk)
WORKFLOW = ROOT / "compare" / "workflow"
SNAKEFILE = WORKFLOW / "Snakefile"
SLURM_PROFILE = WORKFLOW / "profiles" / "slurm"
SNAKEMAKE = ROOT / ".venv" / "bin" / "snakemake"   # scripts/install-deps makes it
DEFAULT_CORES = 2

# SPH spacings [m] per model variant, VOF levels. demo: several minutes on 2 cores (per SPH variant
# ~1 + ~2 min, VOF ~15 s + ~2 min); full: hours (VOF level 4 ~30 min on 2 ranks, SPH 2 mm ~15 min each).
PRESETS = {
    "demo": {"sph": {BASELINE: (0.006, 0.004), "modern": (0.006, 0.004)}, "vof_levels": (1, 2)},
    "full": {"sph": {BASELINE: (0.008, 0.006, 0.004, 0.002), "modern": (0.006, 0.004, 0.003, 0.002)},
             "vof_levels": (1, 2, 4)},
    "modern_convergence": {"sph": {"modern": (0.006, 0.004, 0.003, 0.002)}, "vof_levels": (1, 2)},
    # Resolution bought with speed: the modern preset down to 1 mm, its pairs evaluated once over Verlet
    # lists (the same pairs and terms as the scene's default, summed in another order: round-off, and
    # faster: bench/README.md), against VOF up to level 4. About 1.5 h on 2 cores (1 mm 42 min beside level 4; level 4 alone 28 min).
    "modern_fine": {"sph": {"modern": (0.003, 0.002, 0.0015, 0.001)},
                    "sph_set": ("neighbours.pair_evaluation=once", "neighbours.search=verlet_lists"),
                    "vof_levels": (1, 2, 4)},
}


@dataclass
class Job:
    name: str
    command: list              # the run from scratch; the workflow adds --threads (SPH), --overwrite, --resume
    kind: str = "sph"          # "sph" (surge) or "vof" (validation/openfoam_cases/run)
    run_dir: Path = None       # out/runs/<name>
    inputs: list = field(default_factory=list)   # files whose change reruns it: scene file / VOF case template
    ranks: int = 1             # VOF: MPI ranks (the job's threads)
    spacing_m: float = None    # SPH: dx
    level: int = None          # VOF: mesh level


def scene_file(scene, variant, scenes=None):
    """scenes/<scene>.toml, or scenes/<scene>_<variant>.toml for a variant (scenes: default SCENES)."""
    return Path(scenes or SCENES) / (f"{scene}.toml" if variant == BASELINE else f"{scene}_{variant}.toml")


def vof_case_files(scene, cases=None):
    """The files of the VOF case template validation/openfoam_cases/<scene>/ (sorted); [] if it has none."""
    case = Path(cases or VOF_CASES) / scene
    return sorted(p for p in case.rglob("*") if p.is_file()) if case.is_dir() else []


def jobs(preset, scene, out, vof_parallel=1, scenes=None, surge=None, cases=None, vof_run=None):
    """The runs of a preset: SPH per variant (coarse to fine), then VOF; output folders under out/runs/.

    FileNotFoundError naming the scene file when a variant's file does not exist (cases: the VOF case
    templates, default validation/openfoam_cases; a scene without one is refused the same way).
    surge, vof_run: the engines' commands (default SURGE, VOF_RUN).
    """
    p = PRESETS[preset]
    out_runs = Path(out) / "runs"
    surge = Path(surge or SURGE)
    result = []
    for variant, spacings in p["sph"].items():
        path = scene_file(scene, variant, scenes)
        if not path.is_file():
            raise FileNotFoundError(f"preset {preset!r} runs the {variant} model of {scene}, but {path} does not exist")
        prefix = "sph" if variant == BASELINE else f"sph_{variant}"
        for dx in spacings:
            name = f"{prefix}_dx{dx * 1e3:g}mm"
            cmd = [str(surge), "run", str(path), "--output", str(out_runs / name),
                   "--set", f"particle_spacing={dx:g}"]
            for key_value in p.get("sph_set", ()):  # scene keys the preset sets for every SPH run
                cmd += ["--set", key_value]
            if dx != min(spacings):
                cmd.append("--no-particles")  # only the finest run of a variant feeds the snapshots
            result.append(Job(name, cmd, "sph", out_runs / name, [path], spacing_m=dx))
    case_files = vof_case_files(scene, cases)
    if p["vof_levels"] and not case_files:
        raise FileNotFoundError(f"preset {preset!r} runs interFoam on {scene}, but "
                                f"{Path(cases or VOF_CASES) / scene} holds no case")
    for level in p["vof_levels"]:
        name = f"vof_L{level}"
        cmd = [PYTHON, str(vof_run or VOF_RUN), scene, "--level", str(level), "--output", str(out_runs / name)]
        ranks = 1
        if vof_parallel > 1 and level >= 4:
            ranks = vof_parallel
            cmd += ["--parallel", str(vof_parallel)]  # level 4 takes ~30 min even on 2 ranks
        result.append(Job(name, cmd, "vof", out_runs / name, case_files, ranks=ranks, level=level))
    return result


def is_campaign(out):
    """Whether the folder holds a campaign (of this workflow, or runs/ and logs/ of an earlier one)."""
    out = Path(out)
    return (out / ".snakemake").is_dir() or ((out / "runs").is_dir() and (out / "logs").is_dir())


def prepare_output(out, overwrite):
    """The campaign folder out, made; with overwrite emptied first. A non-empty out that holds no
    campaign is refused (ValueError) unless overwrite; one that holds a campaign is kept, so that the
    workflow skips its completed runs and resumes its interrupted ones. Never the repository or above it."""
    out = Path(out).resolve()
    if out == ROOT or out in ROOT.parents:
        raise ValueError(f"refusing to use {out}: it is or holds the repository")
    if out.exists() and not out.is_dir():
        raise ValueError(f"{out} is not a folder")
    if out.exists() and any(out.iterdir()):
        if overwrite:
            shutil.rmtree(out)
        elif not is_campaign(out):
            raise ValueError(f"{out} is not empty and holds no campaign (use --overwrite)")
    (out / "logs").mkdir(parents=True, exist_ok=True)
    (out / "runs").mkdir(exist_ok=True)
    return out


def snakemake_command(preset, scene, out, vof_parallel=1, filter_hz=None, cores=DEFAULT_CORES, profile=None,
                      dry_run=False, extra=(), surge=None):
    """The Snakemake command line of a campaign in folder out (its working directory); surge: the
    engine binary when not build/sph/surge."""
    config = [f"preset={preset}", f"scene={scene}", f"vof_parallel={int(vof_parallel)}"]
    if filter_hz is not None:
        config.append(f"filter_hz={float(filter_hz)!r}")
    if surge is not None:
        config.append(f"surge={Path(surge).resolve()}")
    extra, more = split_config(extra)   # a second --config would replace the first one, not add to it
    config += more
    cmd = [str(SNAKEMAKE), "--snakefile", str(SNAKEFILE), "--directory", str(out), "--config", *config,
           "--rerun-incomplete", "--keep-going"]
    if profile:
        cmd += ["--profile", str(profile)]
        if dry_run:   # a dry run caps threads at --cores, 1 by default; a cluster run does not
            cmd += ["--cores", "1024"]
    else:
        cmd += ["--cores", str(cores)]
    if dry_run:
        cmd += ["--dry-run", "--quiet", "host", "rules"]
    return cmd + list(extra)


def split_config(args):
    """Snakemake arguments less their --config / -C KEY=VALUE... items, and those items."""
    rest, config, taking = [], [], False
    for a in args:
        if a in ("--config", "-C"):
            taking = True
        elif taking and not a.startswith("-"):
            config.append(a)
        else:
            taking = False
            rest.append(a)
    return rest, config


def check_filter(filter_hz):
    import filters   # numpy: only on Debian's python3
    return filters.check_cutoff(filters.CUTOFF_HZ if filter_hz is None else filter_hz)


def require_programs(need_engines=True, surge=None):
    for exe in ((Path(surge or SURGE), VOF_RUN) if need_engines else ()):
        if not exe.exists():
            raise FileNotFoundError(f"{exe} not found (build surge with `make build`)")
    if not SNAKEMAKE.exists():
        raise FileNotFoundError(f"{SNAKEMAKE} not found (the workflow engine: run scripts/install-deps)")


def engine_inputs(job, surge=None):
    """The engine binary a job's run depends on, as the workflow names it (surge; interFoam where on PATH)."""
    if job.kind == "sph":
        return [Path(surge or SURGE)]
    found = shutil.which("interFoam")
    return [Path(found)] if found else []


def plan(out, preset, scene, vof_parallel=1, surge=None, scenes=None, vof_run=None):
    """What the workflow's jobs would do with the campaign in out, as compare/workflow/run_job.py decides
    it: a list of (name, done, Decision); done = its state/<name>.done marker is there."""
    sys.path.insert(0, str(WORKFLOW))
    import run_job
    out = Path(out)
    surge = None if surge is None else Path(surge).resolve()
    result = []
    for j in jobs(preset, scene, ".", vof_parallel, scenes=scenes, surge=surge, vof_run=vof_run):
        command = j.command + (["--threads", "1"] if j.kind == "sph" else [])
        inputs = [str(p) for p in j.inputs + engine_inputs(j, surge) if p.exists()]
        current = run_job.fingerprint(run_job.strip_threads(command), inputs)
        recorded = run_job.read_json(out / "state" / f"{j.name}.inputs.json")
        result.append((j.name, (out / "state" / f"{j.name}.done").is_file(),
                       run_job.decide(j.kind, out / j.run_dir, current, recorded)))
    return result


def dry_run(preset, scene, out, overwrite=False, vof_parallel=1, filter_hz=None, profile=None, extra=(),
            echo=print, surge=None):
    """Print the run commands, then, for a campaign already in out, what each job would do with its run
    (skip, resume, fresh), then Snakemake's dry run of the workflow (the jobs it would run; of a campaign
    in out, those left, else all). Nothing is written to out. Returns Snakemake's exit code."""
    filter_hz = check_filter(filter_hz)
    for j in jobs(preset, scene, out, vof_parallel, surge=surge):
        echo(" ".join(j.command))
    require_programs(need_engines=False)
    out = Path(out).resolve()
    existing = out.is_dir() and is_campaign(out) and not overwrite
    if existing:
        echo(f"the campaign in {out}:")
        for name, done, d in plan(out, preset, scene, vof_parallel, surge):
            echo(f"  {name}: {'done; if rerun: ' if done else ''}{d.action} ({d.reason})")
    with tempfile.TemporaryDirectory(prefix="campaign_dry_run_") as empty:
        cmd = snakemake_command(preset, scene, out if existing else Path(empty), vof_parallel, filter_hz,
                                profile=profile, dry_run=True, extra=extra, surge=surge)
        return subprocess.call(cmd, cwd=ROOT)


def snakemake_running_in(out):
    """Whether a Snakemake process of this host has out as its --directory."""
    out = Path(out).resolve()
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            argv = [os.fsdecode(a) for a in Path(f"/proc/{entry}/cmdline").read_bytes().split(b"\0")]
        except OSError:
            continue
        if any(Path(a).name == "snakemake" for a in argv) and "--directory" in argv:
            i = argv.index("--directory")
            if i + 1 < len(argv) and Path(argv[i + 1]).resolve() == out:
                return True
    return False


def stale_lock(out):
    """Whether out holds Snakemake's lock though no Snakemake runs in it here: one that was killed hard
    (SIGKILL, the session or machine gone) leaves .snakemake/locks/ behind, and the next one refuses
    to start until it is unlocked."""
    locks = Path(out) / ".snakemake" / "locks"
    return locks.is_dir() and any(locks.iterdir()) and not snakemake_running_in(out)


def run_campaign(preset, scene, out, overwrite=False, vof_parallel=1, dry_run=False, echo=print,
                 filter_hz=None, cores=DEFAULT_CORES, profile=None, extra=(), surge=None):
    """Run the preset's jobs (the Snakemake workflow, `cores` local cores or a cluster profile), then the
    report; returns the metrics dict. dry_run: only print the run commands.

    Everything that can be refused (the cut-off, a missing scene file) is refused before any run. A
    folder holding a campaign is continued: completed runs are skipped, interrupted ones resumed.
    """
    filter_hz = check_filter(filter_hz)
    todo = jobs(preset, scene, out, vof_parallel, surge=surge)
    if dry_run:
        for j in todo:
            echo(" ".join(j.command))
        return None
    require_programs(surge=surge)
    continuing = Path(out).is_dir() and is_campaign(out) and not overwrite
    out = prepare_output(out, overwrite)
    if continuing:
        echo(f"continuing the campaign in {out}: completed runs are kept, interrupted ones resumed")
    cmd = snakemake_command(preset, scene, out, vof_parallel, filter_hz, cores, profile, extra=extra, surge=surge)
    if stale_lock(out):
        echo(f"unlocking {out}: a Snakemake stopped there left its lock, and none runs there now")
        subprocess.run(snakemake_command(preset, scene, out, vof_parallel, filter_hz, cores, extra=["--unlock"],
                                         surge=surge), cwd=ROOT, stdout=subprocess.DEVNULL, check=True)
    # Ctrl-C reaches Snakemake too, which stops its jobs (the engines write their checkpoints) and exits:
    # wait for it (subprocess.call would SIGKILL it on KeyboardInterrupt and leave its lock behind)
    old = signal.signal(signal.SIGINT, lambda signum, frame: None)
    try:
        rc = subprocess.call(cmd, cwd=ROOT)
    finally:
        signal.signal(signal.SIGINT, old)
    if rc != 0:
        raise RuntimeError(f"the workflow stopped (snakemake exit {rc}); the runs' logs are in {out / 'logs'}. "
                           f"The same command continues it: completed runs are skipped, interrupted ones resumed")
    return json.loads((out / "metrics.json").read_text())
