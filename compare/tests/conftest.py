# SPDX-License-Identifier: BSD-3-Clause
"""compare/ is a folder of modules, not an installed package: put it on the path for the tests."""
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
DATA = HERE / "data"
