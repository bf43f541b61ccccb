# SPDX-License-Identifier: BSD-3-Clause
"""The 3D wet bed goes in where the SPH scene puts it in: only where it is resolved two cells
(particles) deep, so that the levels checked against each other solve the same problem."""
import re
import tomllib
from pathlib import Path

import pytest

import run_case

SCENE = Path(__file__).resolve().parents[3] / "scenes" / "tall_column_3d.toml"


@pytest.mark.parametrize("level, choice, wanted", [
    (1, "auto", False), (2, "auto", False), (4, "auto", True),
    (1, "on", True), (4, "off", False),
])
def test_wet_layer_by_level(level, choice, wanted):
    cfg = run_case.load_scene("tall_column_3d")
    assert run_case.wet_layer_wanted(cfg, level, choice) is wanted


def test_no_wet_layer_in_a_scene_without_one():
    cfg = run_case.load_scene("dam_break_obstacle_2d")
    assert run_case.wet_layer_wanted(cfg, 4, "auto") is False


def test_same_rule_as_the_sph_scene():
    """SPH puts the bed in at particle_spacing <= needs_spacing, i.e. from bed/needs_spacing
    particle layers (2); VOF from the first level at which setFields fills as many cell layers
    (cells whose centre is under the bed's top; nz from meshLevel, times the level)."""
    scene = tomllib.loads(SCENE.read_text())
    beds = [f for f in scene["fluid"] if "needs_spacing" in f]
    bed_top = {f["max"][2] for f in beds}
    needs = {f["needs_spacing"] for f in beds}
    assert len(bed_top) == 1 and len(needs) == 1
    bed_top, needs = bed_top.pop(), needs.pop()
    sph_layers = round(bed_top / needs)
    text = (run_case.HERE / "tall_column_3d" / "system" / "meshLevel").read_text()
    nz = int(re.search(r"^nz\s+(\d+);", text, re.M).group(1))
    height = scene["tank"]["size"][2]

    def cell_layers(level):
        dz = height / (nz * level)
        return sum(1 for k in range(nz * level) if (k + 0.5) * dz < bed_top)

    first = min(n for n in range(1, 9) if cell_layers(n) >= sph_layers)
    assert sph_layers == 2 and first == 4
    assert run_case.load_scene("tall_column_3d")["wet_layer"]["from_level"] == first
