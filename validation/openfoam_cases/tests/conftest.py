# SPDX-License-Identifier: BSD-3-Clause
"""Shared test set-up: import path of the case tools, OpenFOAM presence, paths."""
import shutil
import sys
from pathlib import Path

import pytest

CASES = Path(__file__).resolve().parents[1]
DATA = Path(__file__).resolve().parent / "data"
sys.path.insert(0, str(CASES))


@pytest.fixture(scope="session")
def openfoam():
    """Fail (not skip) without OpenFOAM: this suite exists to check the VOF reference."""
    missing = [p for p in ("blockMesh", "checkMesh", "setFields", "interFoam", "topoSet",
                           "subsetMesh") if shutil.which(p) is None]
    if missing:
        pytest.fail("OpenFOAM programs missing: %s (run scripts/install-deps)" % ", ".join(missing))
    return True
