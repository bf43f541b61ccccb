# SPDX-License-Identifier: BSD-3-Clause
"""What compare/ must know about each scene beyond its results folders (geometry from scenes/*.toml).

free_run_x_max [m]: the first obstacle or wall in the front's way (the front converges only before
it; also the Martin & Moyce window). tank [m]: plot limits. snapshot_times [s]: the snapshot rows.
"""
SCENES = {
    "dam_break_obstacle_2d": {"free_run_x_max": 0.292, "tank": (0.584, 0.584),
                              "obstacles": [((0.292, 0.0), (0.316, 0.048))],
                              "snapshot_times": (0.1, 0.2, 0.3, 0.4)},
    "wall_impact_2d": {"free_run_x_max": 1.6, "tank": (1.6, 1.0), "obstacles": [],
                       "snapshot_times": (0.2, 0.4, 0.6, 0.8)},
}


def facts(scene):
    """The scene's entry ({} for a scene not listed: metrics then skip what needs it)."""
    return SCENES.get(scene, {})
