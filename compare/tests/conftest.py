# SPDX-License-Identifier: BSD-3-Clause
"""compare/ is a folder of modules, not an installed package: put it on the path for the tests."""
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
DATA = HERE / "data"


def write(path, text=""):
    """Writes text to path, making its folder; returns path."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path
