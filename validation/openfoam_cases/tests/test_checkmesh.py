# SPDX-License-Identifier: BSD-3-Clause
"""Every case meshes at level 1 (in a copy) and passes checkMesh, with the expected size."""
import pytest

import run_case

# cells at level 1: damBreak's 5-block layout without the obstacle block; 160 x 100; the 3D
# tank 80 x 30 x 37 minus the 6 x 6 x 37 column
EXPECTED_CELLS = {"dam_break_obstacle_2d": 2268, "wall_impact_2d": 16000, "tall_column_3d": 87468}
# patches each mesh must have (the force is integrated on obstacle/column)
EXPECTED_PATCHES = {"dam_break_obstacle_2d": ("obstacle", "atmosphere", "rightWall"),
                    "wall_impact_2d": ("rightWall", "atmosphere"),
                    "tall_column_3d": ("column", "walls", "atmosphere")}


@pytest.mark.parametrize("scene", run_case.SCENES)
def test_level1_mesh_passes_checkmesh(scene, tmp_path, openfoam):
    cfg = run_case.load_scene(scene)
    case = tmp_path / "case"
    run_case.prepare_case(scene, 1, case, cfg["end_time_s"])
    cells = run_case.mesh_case(cfg, case, log=lambda *_: None)
    assert cells == EXPECTED_CELLS[scene]
    boundary = (case / "constant" / "polyMesh" / "boundary").read_text()
    for patch in EXPECTED_PATCHES[scene]:
        assert patch in boundary
    # the template itself stays pristine
    assert not (run_case.HERE / scene / "constant" / "polyMesh").exists()
    assert not (run_case.HERE / scene / "0").exists()


def test_column_patch_has_the_column_faces(tmp_path, openfoam):
    """subsetMesh put exactly the 4 sides x 6 cells x 37 layers into `column`."""
    cfg = run_case.load_scene("tall_column_3d")
    case = tmp_path / "case"
    run_case.prepare_case("tall_column_3d", 1, case, 1.5)
    run_case.mesh_case(cfg, case, log=lambda *_: None)
    text = (case / "log.checkMesh").read_text()
    line = [l for l in text.splitlines() if l.strip().startswith("column")][0]
    assert int(line.split()[1]) == 4 * 6 * 37


def test_level_scales_every_direction(tmp_path):
    import case_copy
    case = tmp_path / "case"
    run_case.prepare_case("dam_break_obstacle_2d", 4, case, 1.0)
    text = (case / "system" / "meshLevel").read_text()
    for name, n in (("nxLeft", 92), ("nxObst", 16), ("nxRight", 76), ("nyLow", 32), ("nyUp", 168)):
        assert "%s %d;" % (name, n) in " ".join(text.split())
    case_copy.set_subdomains(case, 2)
    assert "(2 1 1)" in (case / "system" / "decomposeParDict").read_text()
