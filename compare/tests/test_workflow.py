# SPDX-License-Identifier: BSD-3-Clause
"""The campaign's Snakemake workflow (compare/workflow): its jobs are campaign.py's, the Slurm profile's dry
run, and the whole loop through Snakemake with stand-in engines (compare/tests/fakes: no solver runs); the
skip / resume / rerun decisions alone are in test_run_job.py. Needs .venv/ (scripts/install-deps): fails without."""
import json
import os
import re
import shlex
import shutil
import signal
import socket
import subprocess
import sys
import time

import pytest

from conftest import DATA, HERE, write

COMPARE = HERE.parent
ROOT = COMPARE.parent
sys.path.insert(0, str(COMPARE / "workflow"))
import campaign  # noqa: E402
import run_job  # noqa: E402
from run_job import FAIL, FRESH, RESUME, SKIP  # noqa: E402

FAKES = HERE / "fakes"
SCENE = "dam_break_obstacle_2d"


def snakemake(workdir, *args, env=None, config=()):
    assert campaign.SNAKEMAKE.exists(), f"{campaign.SNAKEMAKE} missing: run scripts/install-deps"
    cmd = [str(campaign.SNAKEMAKE), "--snakefile", str(campaign.SNAKEFILE), "--directory", str(workdir),
           "--config", *config, *args]
    return subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, env=env, timeout=240)


def dry_run_jobs(text):
    """The jobs of Snakemake's dry-run output (-n -p): dicts of rule, output, wildcards, threads,
    resources, shell."""
    found = []
    for line in text.splitlines():
        m = re.match(r"^(?:local)?rule (\w+):$", line)
        if m:
            found.append({"rule": m.group(1)})
        elif found and line.startswith("    ") and ": " in line:
            key, value = line.strip().split(": ", 1)
            found[-1][key] = value
        elif found and line.startswith("Shell command: "):
            found[-1]["shell"] = line[len("Shell command: "):]
    return found


@pytest.fixture
def fake_surge(tmp_path):
    exe = tmp_path / "bin" / "surge"
    exe.parent.mkdir()
    shutil.copy(FAKES / "surge", exe)
    return exe


@pytest.mark.parametrize("preset", sorted(campaign.PRESETS))
def test_the_workflow_runs_exactly_the_campaign_jobs(tmp_path, fake_surge, preset):
    (tmp_path / "w").mkdir()
    r = snakemake(tmp_path / "w", "--cores", "2", "-n", "-p", config=[f"preset={preset}", f"surge={fake_surge}"])
    assert r.returncode == 0, r.stdout + r.stderr
    found = dry_run_jobs(r.stdout + r.stderr)
    want = campaign.jobs(preset, SCENE, ".", vof_parallel=2, surge=fake_surge)
    runs = [j for j in found if j["rule"] in ("sph_run", "vof_run")]
    assert sorted(j["wildcards"] for j in runs) == sorted(f"name={w.name}" for w in want)
    by_name = {j["wildcards"][len("name="):]: j for j in runs}
    for w in want:
        job = by_name[w.name]
        assert job["rule"] == f"{w.kind}_run" and job["output"] == f"state/{w.name}.done"
        assert job["shell"].endswith(" -- " + shlex.join(w.command)), job["shell"]   # campaign.py's command
        assert int(job.get("threads", 1)) == (2 if w.kind == "sph" else w.ranks)
    reports = [j for j in found if j["rule"] == "report"]
    assert len(reports) == 1
    assert set(f"state/{w.name}.done" for w in want) <= set(reports[0]["input"].split(", "))
    assert sorted(reports[0]["output"].split(", ")) == ["metrics.json", "report.md"]
    assert not any((tmp_path / "w").iterdir()) or set(os.listdir(tmp_path / "w")) <= {".snakemake"}


def test_slurm_profile_dry_run_needs_no_slurm(tmp_path, fake_surge):
    """Snakemake's dry run replaces the executor by its own: the profile and the Slurm plugin are loaded and
    checked, no sbatch / sinfo / sacct is called (none on this machine's PATH, none needed)."""
    r = subprocess.run([str(campaign.SNAKEMAKE.parent / "python"), "-c", "import snakemake_executor_plugin_slurm"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    (tmp_path / "w").mkdir()
    env = dict(os.environ, PATH="/usr/bin:/bin")   # no Slurm commands, whatever the machine has
    r = snakemake(tmp_path / "w", "--profile", str(campaign.SLURM_PROFILE), "--cores", "1024", "-n",
                  env=env, config=["preset=full", "vof_parallel=2", f"surge={fake_surge}"])
    text = r.stdout + r.stderr
    assert r.returncode == 0, text
    assert "Using profile" in text and "This was a dry-run" in text
    found = dry_run_jobs(text)
    runs = [j for j in found if j["rule"] in ("sph_run", "vof_run")]
    assert len(runs) == len(campaign.jobs("full", SCENE, ".", 2, surge=fake_surge)) == 11
    for j in runs:
        res = dict(kv.split("=", 1) for kv in j["resources"].split(", "))
        assert res["slurm_partition"] == "compute" and int(res["runtime"]) >= 15
        if j["rule"] == "sph_run":
            assert j["threads"] == "8" and res["mem_mb"] == "4000"          # set-threads, set-resources
            assert "--threads 8" in j["shell"]
        else:
            assert res["mem_mb"] == "8000"
            assert int(j.get("threads", 1)) == (2 if j["wildcards"] == "name=vof_L4" else 1)
    vof4 = next(j for j in runs if j["wildcards"] == "name=vof_L4")
    assert dict(kv.split("=", 1) for kv in vof4["resources"].split(", "))["runtime"] == "128"
    # and through the front, writing nothing
    r = subprocess.run([sys.executable, str(COMPARE / "campaign"), "--preset", "full", "--output", str(tmp_path / "c"),
                        "--profile", str(campaign.SLURM_PROFILE), "--surge", str(fake_surge), "--dry-run"],
                       capture_output=True, text=True, env=env, timeout=240)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "sph_run        8" in r.stdout and not (tmp_path / "c").exists()


def test_config_after_the_separator_joins_the_campaigns_own():
    cmd = campaign.snakemake_command("full", SCENE, "/tmp/o", 2, 100.0,
                                     extra=["--config", "runtime_scale=3", "--forcerun", "state/x.done"])
    assert cmd.count("--config") == 1
    i = cmd.index("--config")
    assert cmd[i + 1:i + 6] == ["preset=full", f"scene={SCENE}", "vof_parallel=2", "filter_hz=100.0", "runtime_scale=3"]
    assert cmd[-2:] == ["--forcerun", "state/x.done"]


def test_a_stale_lock_is_told_from_a_live_snakemake(tmp_path):
    out = tmp_path / "c"
    assert not campaign.stale_lock(out)
    write(out / ".snakemake" / "locks" / "0.input.lock", "x")
    assert campaign.stale_lock(out)
    live = subprocess.Popen(["bash", "-c", "sleep 30; true", str(campaign.SNAKEMAKE), "--directory", str(out)])
    try:
        time.sleep(0.2)
        assert campaign.snakemake_running_in(out) and not campaign.stale_lock(out)
        assert not campaign.snakemake_running_in(tmp_path)
    finally:
        live.kill()


# --- the whole loop through Snakemake, with stand-in engines -------------------------------------------------

def calls(path):
    return path.read_text().splitlines() if path.exists() else []


def test_workflow_skips_resumes_and_reruns(tmp_path, fake_surge):
    scenes = tmp_path / "scenes"
    scenes.mkdir()
    for name in (SCENE, f"{SCENE}_modern"):
        shutil.copy(campaign.SCENES / f"{name}.toml", scenes)
    out = tmp_path / "c"
    out.mkdir()
    log = tmp_path / "calls"
    env = dict(os.environ, FAKE_SURGE_CALLS=str(log), FAKE_VOF_CALLS=str(log), FAKE_SAMPLES=str(DATA))
    config = ["preset=demo", f"surge={fake_surge}", f"vof_run={FAKES / 'vof_run'}", f"scenes={scenes}"]

    markers = [f"state/{j.name}.done" for j in campaign.jobs("demo", SCENE, ".", scenes=scenes)]

    def run(report=False, **extra):
        """One start; without report the runs only (the report takes most of a start's time)."""
        if log.exists():
            log.unlink()
        r = snakemake(out, "--cores", "2", "--rerun-incomplete", "--keep-going", *([] if report else markers),
                      env=dict(env, **extra), config=config)
        return r.returncode, r.stdout + r.stderr, calls(log)

    # 1. one SPH run is interrupted (exit 143, checkpoint), one VOF run cut off: the others complete
    rc, text, seen = run(FAKE_SURGE_INTERRUPT="sph_dx4mm", FAKE_VOF_CUT="vof_L2")
    assert rc != 0 and len(seen) == 6, text
    assert (out / "runs" / "sph_dx4mm" / "checkpoint").is_dir()                # Snakemake left the folder
    assert json.loads((out / "runs" / "sph_dx4mm" / "run.json").read_text())["status"] == "interrupted"
    assert (out / "runs" / "vof_L2" / "case" / "0.3").is_dir()
    assert sorted(p.name for p in (out / "state").glob("*.done")) == [
        "sph_dx6mm.done", "sph_modern_dx4mm.done", "sph_modern_dx6mm.done", "vof_L1.done"]
    assert not (out / "report.md").exists()
    # 2. again: the two are resumed, nothing else runs; the report is written
    rc, text, seen = run(report=True)
    assert rc == 0, text
    assert sorted(seen) == sorted([
        f"run {scenes / SCENE}.toml --output runs/sph_dx4mm --set particle_spacing=0.004 --threads 2 --resume",
        f"{SCENE} --level 2 --output runs/vof_L2 --resume"])
    metrics = json.loads((out / "metrics.json").read_text())
    assert len(metrics["runs"]) == 6 and (out / "report.md").stat().st_size > 0
    history = (out / "logs" / "sph_dx4mm.log").read_text()
    assert "fresh: no earlier run" in history and "resume: interrupted, with a checkpoint" in history
    assert "==== exit 143" in history and history.rstrip().endswith("==== exit 0")
    # 3. again: nothing to do
    rc, text, seen = run(report=True)
    assert rc == 0 and seen == [] and "Nothing to be done" in text, text
    # 4. a scene file is touched, not changed: Snakemake compares its checksum, nothing runs
    os.utime(scenes / f"{SCENE}.toml")
    rc, text, seen = run()
    assert rc == 0 and seen == [], text
    # 5. the shipped scene changes: its two runs rerun, the modern ones and VOF are kept. sph_dx4mm has a
    # checkpoint, so surge is asked to continue it first, refuses (completed), and it runs afresh
    with open(scenes / f"{SCENE}.toml", "a") as f:
        f.write("\n# changed\n")
    rc, text, seen = run()
    assert rc == 0, text
    assert sorted(s.split("--output ")[1].split()[0] for s in seen) == ["runs/sph_dx4mm", "runs/sph_dx4mm",
                                                                       "runs/sph_dx6mm"]
    assert sum(s.endswith("--resume") for s in seen) == 1 and sum(s.endswith("--overwrite") for s in seen) == 2
    assert "surge refused the resume" in text
    # 6. the engine is rebuilt: every SPH run reruns from scratch, VOF is kept
    with open(fake_surge, "a") as f:
        f.write("# rebuilt\n")
    rc, text, seen = run()
    assert rc == 0, text
    assert len(seen) == 4 and all(s.startswith("run ") and s.endswith("--overwrite") for s in seen), seen
    # 7. what compare/campaign --dry-run would show now: every job skips
    plan = campaign.plan(out, "demo", SCENE, surge=fake_surge, scenes=scenes, vof_run=FAKES / "vof_run")
    assert [(n, done, d.action) for n, done, d in plan] == [(j.name, True, SKIP) for j in
                                                           campaign.jobs("demo", SCENE, ".", scenes=scenes)]
    # 8. a run that went unstable is refused at once, not rerun (its marker and the report removed, so
    # that Snakemake needs it again: a missing marker under an up-to-date report alone does not)
    rc, text, seen = run(report=True)   # the report of the runs of 5 and 6 first
    assert rc == 0 and seen == [], text
    info = json.loads((out / "runs" / "sph_dx6mm" / "run.json").read_text())
    (out / "runs" / "sph_dx6mm" / "run.json").write_text(json.dumps(dict(info, status="unstable")))
    (out / "state" / "sph_dx6mm.done").unlink()
    (out / "report.md").unlink()
    rc, text, seen = run(report=True)
    assert rc != 0 and seen == [] and "went unstable from the same inputs" in text, text
    # 9. to run one run again: remove its folder and force its job
    shutil.rmtree(out / "runs" / "sph_dx6mm")
    if log.exists():
        log.unlink()
    r = snakemake(out, "--cores", "2", "--rerun-incomplete", "--forcerun", "state/sph_dx6mm.done", *markers,
                  env=env, config=config)
    assert r.returncode == 0, r.stdout + r.stderr
    assert [s.split("--output ")[1].split()[0] for s in calls(log)] == ["runs/sph_dx6mm"]


@pytest.mark.parametrize("who", ["group", "runner"])
def test_a_stop_signal_reaches_the_engine_once(tmp_path, fake_surge, who):
    """Ctrl-C signals the whole process group (runner and engine): the engine must still stop cleanly, not
    die of a second SIGINT. A SIGTERM to the runner alone must reach the engine."""
    ready = tmp_path / "ready"
    scene = write(tmp_path / "scene.toml", "")
    cmd = [campaign.PYTHON, str(COMPARE / "workflow" / "run_job.py"), "run", "sph", "x", "--run-dir", "runs/x",
           "--state", "state", "--log", "logs/x.log", "--threads", "1", "--inputs", str(scene), str(fake_surge),
           "--", str(fake_surge), "run", str(scene), "--output", "runs/x"]
    p = subprocess.Popen(cmd, cwd=tmp_path, env=dict(os.environ, FAKE_SURGE_WAIT=str(ready), FAKE_SAMPLES=str(DATA)),
                         start_new_session=True, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    deadline = time.monotonic() + 30
    while not ready.exists() and time.monotonic() < deadline:
        time.sleep(0.02)
    assert ready.exists()
    if who == "group":
        os.killpg(p.pid, signal.SIGINT)
    else:
        p.send_signal(signal.SIGTERM)
    out, _ = p.communicate(timeout=60)
    assert p.returncode in (130, 143), out
    assert "interrupted" in out and "running the campaign again continues it" in out
    info = json.loads((tmp_path / "runs" / "x" / "run.json").read_text())
    assert info["status"] == "interrupted" and (tmp_path / "runs" / "x" / "checkpoint").is_dir()
    assert not (tmp_path / "state" / "x.done").exists()
    assert "surge: interrupted" in (tmp_path / "logs" / "x.log").read_text()


def test_ctrl_c_stops_the_workflow_cleanly_and_the_next_start_resumes(tmp_path, fake_surge):
    """SIGINT to Snakemake's whole process group, as Ctrl-C in its terminal: Snakemake waits for its jobs,
    the engine writes its checkpoint, the lock is released; the next start resumes the run."""
    out = tmp_path / "c"
    out.mkdir()
    ready = tmp_path / "ready"
    config = ["preset=demo", f"surge={fake_surge}", f"vof_run={FAKES / 'vof_run'}"]
    cmd = [str(campaign.SNAKEMAKE), "--snakefile", str(campaign.SNAKEFILE), "--directory", str(out), "--config",
           *config, "--cores", "2", "--rerun-incomplete", "--keep-going"]
    env = dict(os.environ, FAKE_SURGE_WAIT=str(ready), FAKE_SAMPLES=str(DATA))
    p = subprocess.Popen(cmd, cwd=ROOT, env=env, start_new_session=True, stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, text=True)
    deadline = time.monotonic() + 60
    while not ready.exists() and time.monotonic() < deadline:
        time.sleep(0.05)
    assert ready.exists()
    os.killpg(p.pid, signal.SIGINT)
    text, _ = p.communicate(timeout=120)
    assert p.returncode != 0 and "Terminating processes on user request" in text, text
    stopped = [d for d in (out / "runs").iterdir() if d.is_dir()]
    assert len(stopped) == 1, text
    info = json.loads((stopped[0] / "run.json").read_text())
    assert info["status"] == "interrupted" and (stopped[0] / "checkpoint").is_dir()
    assert not (out / ".snakemake" / "locks").is_dir() or not any((out / ".snakemake" / "locks").iterdir())
    log = tmp_path / "calls"
    markers = [f"state/{j.name}.done" for j in campaign.jobs("demo", SCENE, ".")]
    r = snakemake(out, "--cores", "2", "--rerun-incomplete", "--keep-going", *markers, config=config,
                  env=dict(os.environ, FAKE_SAMPLES=str(DATA), FAKE_SURGE_CALLS=str(log)))
    assert r.returncode == 0, r.stdout + r.stderr
    resumed = [c for c in calls(log) if c.endswith("--resume")]
    assert [c.split("--output ")[1].split()[0] for c in resumed] == [f"runs/{stopped[0].name}"]
