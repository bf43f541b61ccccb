# SPDX-License-Identifier: BSD-3-Clause
"""Running OpenFOAM programs on a case: environment, log files, errors.

Debian's OpenFOAM v1912 binaries are on PATH but need WM_PROJECT_DIR to find their etc/ files
(controlDict defaults, function-object templates); set it here when the caller has not.
Each program writes case/log.<name> so that a failed run can be inspected afterwards.
"""
import os
import shutil
import subprocess
import time
from pathlib import Path

DEFAULT_PROJECT_DIR = "/usr/share/openfoam"


class FoamError(RuntimeError):
    """An OpenFOAM program failed; the message names its log and quotes its tail."""


def foam_env():
    env = dict(os.environ)
    env.setdefault("WM_PROJECT_DIR", DEFAULT_PROJECT_DIR)
    # mpirun refuses to start as root unless told; containers and CI often run as root.
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    return env


def require_programs(names):
    missing = [n for n in names if shutil.which(n) is None]
    if missing:
        raise FoamError("OpenFOAM programs not on PATH: %s (install Debian's `openfoam` package, "
                        "see scripts/install-deps)" % ", ".join(missing))


def run_foam(case_dir, args, log_name=None, nprocs=1):
    """Run `args` (a list, program first) in case_dir; return its wall time [s].

    With nprocs > 1 the program runs under mpirun with -parallel.
    """
    case_dir = Path(case_dir)
    program = args[0]
    cmd = list(args)
    if nprocs > 1:
        cmd = ["mpirun", "--oversubscribe", "-np", str(nprocs)] + cmd + ["-parallel"]
    log_path = case_dir / ("log." + (log_name or program))
    start = time.monotonic()
    env = foam_env()
    env["PWD"] = str(case_dir.resolve())  # else OpenFOAM warns that PWD is not the cwd
    with open(log_path, "w") as log:
        proc = subprocess.run(cmd, cwd=case_dir, env=env, stdout=log,
                              stderr=subprocess.STDOUT)
    wall = time.monotonic() - start
    text = log_path.read_text(errors="replace")
    # OpenFOAM sometimes exits 0 after a FOAM FATAL ERROR in a sub-process; trust the log too.
    if proc.returncode != 0 or "FOAM FATAL" in text:
        tail = "\n".join(text.splitlines()[-25:])
        raise FoamError("%s failed (exit %d), see %s:\n%s"
                        % (" ".join(cmd), proc.returncode, log_path, tail))
    return wall
