# SPDX-License-Identifier: BSD-3-Clause
"""Reader of one run folder in the shared results layout (docs/results-layout.md).

SPH (`surge run`) and VOF (`validation/openfoam_cases/run`) write the same layout, so one reader
serves both: run.json (what was run, how big, how long) and measurements/<name>.csv (time series,
first column `time [s]`, then `<quantity> [<unit>]`, nan where undefined).
"""
import json
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

# Model variants of a scene: surge names a run after its scene file, so scenes/<scene>_<variant>.toml
# gives the scene name "<scene>_<variant>"; it is compared with <scene>'s VOF runs and lab data.
VARIANTS = ("modern",)
_HEADER = re.compile(r"^\s*(?P<name>[^\[\]]+?)\s*\[(?P<unit>[^\]]*)\]\s*$")


@dataclass
class Series:
    """One measurements/<name>.csv: `time` [s] and one array per quantity (unit in `units`)."""
    name: str
    time: np.ndarray
    columns: dict
    units: dict

    def __getitem__(self, quantity):
        return self.columns[quantity]


def read_measurement(path):
    """Read one measurements CSV; the header must follow the layout (errors name the file)."""
    path = Path(path)
    with open(path) as f:
        header = f.readline().strip().split(",")
    parsed = []
    for text in header:
        m = _HEADER.match(text)
        if not m:
            raise ValueError(f"{path}: column header {text!r} is not '<quantity> [<unit>]'")
        parsed.append((m["name"], m["unit"]))
    if parsed[0] != ("time", "s"):
        raise ValueError(f"{path}: first column must be 'time [s]', got {header[0]!r}")
    # loadtxt reads 'nan' as NaN, which is how the layout marks undefined values.
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2) if _has_rows(path) \
        else np.empty((0, len(parsed)))
    if data.shape[1] != len(parsed):
        raise ValueError(f"{path}: {data.shape[1]} values per row, {len(parsed)} columns in the header")
    t = data[:, 0]
    if np.any(np.diff(t) < 0):
        raise ValueError(f"{path}: time is not increasing")
    columns = {name: data[:, i] for i, (name, _) in enumerate(parsed) if i > 0}
    units = {name: unit for i, (name, unit) in enumerate(parsed) if i > 0}
    return Series(path.stem, t, columns, units)


def _has_rows(path):
    with open(path) as f:
        f.readline()
        return bool(f.readline().strip())


@dataclass
class Run:
    """One results folder: `info` is run.json, `measurements` maps CSV name -> Series."""
    path: Path
    info: dict
    measurements: dict = field(default_factory=dict)

    @property
    def method(self):
        return self.info["method"]

    @property
    def scene(self):
        """The scene compared against (a variant's base scene)."""
        return split_variant(self.info["scene"])[0]

    @property
    def variant(self):
        """The model variant ("modern") or None for the scene as shipped."""
        return split_variant(self.info["scene"])[1]

    @property
    def resolution_m(self):
        return float(self.info.get("resolution_m", float("nan")))

    @property
    def label(self):
        """Legend text naming method, variant and resolution, e.g. 'SPH modern dx = 4 mm', 'VOF level 2'."""
        variant = f"{self.variant} " if self.variant else ""
        return f"{self.method.upper()} {variant}{self.info.get('resolution_label', self.path.name)}"

    @property
    def size(self):
        """Particles (SPH) or cells (VOF): the number of unknowns' carriers."""
        return self.info.get("particles", self.info.get("cells"))

    @property
    def wall_s(self):
        return self.info.get("wall_s")

    @property
    def status(self):
        """run.json's "status" ("completed", "unstable", "interrupted", ...); a VOF run writes none when done."""
        return self.info.get("status", "completed")

    def particle_files(self):
        """SPH snapshots: sorted OUTPUT/particles/particles_NNNNNN.vtp (empty list if none)."""
        return sorted((self.path / "particles").glob("particles_*.vtp"))

    def vof_case(self):
        """VOF: the OpenFOAM case folder OUTPUT/case/ (None if absent)."""
        case = self.path / "case"
        return case if case.is_dir() else None


def split_variant(scene):
    """("dam_break_obstacle_2d", "modern") for "dam_break_obstacle_2d_modern"; (scene, None) otherwise."""
    for v in VARIANTS:
        if scene.endswith("_" + v):
            return scene[:-len(v) - 1], v
    return scene, None


def read_run(path):
    """Read run.json and every measurement it lists (plus any other measurements/*.csv)."""
    path = Path(path)
    info_path = path / "run.json"
    if not info_path.is_file():
        raise FileNotFoundError(f"{path}: no run.json (not a results folder, or the run has not finished)")
    with open(info_path) as f:
        info = json.load(f)
    for key in ("method", "scene"):
        if key not in info:
            raise ValueError(f"{info_path}: key {key!r} missing")
    files = [path / m for m in info.get("measurements", [])]
    files += [p for p in sorted((path / "measurements").glob("*.csv")) if p not in files]
    run = Run(path, info)
    for p in files:
        if not p.is_file():
            raise FileNotFoundError(f"{info_path} lists {p.relative_to(path)}, which does not exist")
        series = read_measurement(p)
        run.measurements[series.name] = series
    return run
