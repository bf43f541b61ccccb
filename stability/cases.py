# SPDX-License-Identifier: BSD-3-Clause
"""The stability hard cases (issue 6), the model choices they run under, and what "stable"
means for each, as measured criteria.

A case is a scene plus --set overrides. A criterion reads the run's measurements and returns a
Criterion: what was measured, against which bound, passed or not. Bounds are the issue's:
still water max|v| < 1 % of sqrt(g H) after settling, pressure hydrostatic within 5 %, no
spurious surface waves; the repeated wall impact keeps its mass exactly, never rises in total
energy and loses no particle.
"""
import math
import re
from dataclasses import dataclass, field
from typing import Callable, List

import numpy as np

G = 9.81       # [m/s^2], as the scenes
RHO0 = 1000.0  # [kg/m^3]

# The paper's baseline is each scene as written (Verlet time stepping, which the paper does not fix);
# a model choice adds overrides.
MODELS = {
    "baseline": [],
    "predictor-corrector": ["time_stepping.scheme=predictor_corrector"],
    "two-step Verlet": ["time_stepping.scheme=two_step_verlet"],
    "artificial viscosity 0.01": ["artificial_viscosity.alpha=0.01"],
    "delta-SPH 0.1": ["density_diffusion.delta=0.1"],
    "no tension": ["equation_of_state.negative_pressure=zero"],
    "no XSPH": ["xsph.epsilon=0"],
    # the pair-term choices of scenes/*_modern.toml (issue 11), on each hard case's own geometry and
    # walls (the Adami walls of the modern scenes cannot be switched on by --set)
    "modern terms": ["density_diffusion.model=fourtakas_2019", "artificial_viscosity.alpha=0.01",
                     "xsph.neighbours=fluid"],
    # DualSPHysics' combination: its default time scheme with dissipating terms
    "modern terms, two-step Verlet": ["density_diffusion.model=fourtakas_2019", "artificial_viscosity.alpha=0.01",
                                      "xsph.neighbours=fluid", "time_stepping.scheme=two_step_verlet"],
    # the modern terms with particle shifting (Lind et al. 2012), against the clumping under tension
    "modern terms, shifting": ["density_diffusion.model=fourtakas_2019", "artificial_viscosity.alpha=0.01",
                               "xsph.neighbours=fluid", "shifting.model=lind_2012"],
    "as written": [],  # a scene that already declares its model (the *_modern.toml presets)
}
ALL_MODELS = [m for m in MODELS if m != "as written"]


@dataclass
class Criterion:
    text: str
    passed: bool

    def as_dict(self):
        return {"text": self.text, "passed": bool(self.passed)}


def still_water(depth, sensor_depth):
    """Still water, judged over the last quarter of the run (after settling): max|v| < 1 % of
    sqrt(g H); the wall sensor's mean within 5 % of rho g d; the mid-tank surface within 1 % of H
    of its mean (no spurious waves)."""
    def check(run, end):
        settle_s = 0.75 * end
        t = run.time
        late = t >= settle_s
        out = []
        v_max = float(np.max(run.d["max_speed [m/s]"][late]))
        bound = 0.01 * math.sqrt(G * depth)
        out.append(Criterion("max|v| over the last quarter %.2g m/s (< %.3g)" % (v_max, bound),
                             v_max < bound))
        p = run.series("pressure")
        if p is not None:
            pt = p["time [s]"] >= settle_s
            p_mean = float(np.mean(p["P_wall [Pa]"][pt]))
            p_hyd = RHO0 * G * sensor_depth
            err = p_mean / p_hyd - 1
            out.append(Criterion("wall pressure %+.1f %% of hydrostatic" % (100 * err), abs(err) < 0.05))
        h = run.series("gauges")
        if h is not None:
            ht = h["time [s]"] >= settle_s
            eta = h["H_mid [m]"][ht]
            amp = float(np.max(np.abs(eta - np.mean(eta))))
            out.append(Criterion("surface waves %.1f mm (< %.1f)" % (1e3 * amp, 10 * depth), amp < 0.01 * depth))
        return out
    return check


def conservation(run, end):
    """Repeated impacts in a closed tank: mass exact, total energy never above E_0, no loss."""
    s = run.summary()
    return [Criterion("mass drift %.1e" % s["mass_drift"], s["mass_drift"] == 0.0),
            Criterion("energy rise %+.1e" % s["energy_rise"], s["energy_rise"] <= 0.0),
            Criterion("%d particles lost" % s["lost"], s["lost"] == 0)]


def no_criteria(run, end):
    return []


@dataclass
class Case:
    name: str
    scene: str
    overrides: List[str] = field(default_factory=list)
    models: List[str] = field(default_factory=lambda: list(ALL_MODELS))
    criteria: Callable = no_criteria

    def end_time(self, root):
        for o in self.overrides:
            if o.startswith("end_time="):
                return float(o.split("=", 1)[1])
        m = re.search(r"^end_time\s*=\s*([0-9.eE+-]+)", (root / self.scene).read_text(), re.M)
        return float(m.group(1))


CASES = [
    Case("still water 2D, 20 s", "stability/still_water_2d.toml",
         criteria=still_water(depth=0.2, sensor_depth=0.15)),
    Case("still water 3D, 20 s, dx = 25 mm", "stability/still_water_3d.toml", ["particle_spacing=0.025"],
         models=["baseline", "artificial viscosity 0.01", "modern terms", "modern terms, shifting"],
         criteria=still_water(depth=0.2, sensor_depth=0.14)),
    Case("tall narrow column h/w = 4", "stability/tall_narrow_column_2d.toml"),
    Case("dam break, 10 across (dx = 14.6 mm)", "scenes/dam_break_obstacle_2d.toml",
         ["particle_spacing=0.01461"], models=["baseline"]),
    Case("dam break, 100 across (dx = 1.46 mm)", "scenes/dam_break_obstacle_2d.toml",
         ["particle_spacing=0.001461"], models=["baseline", "no XSPH", "modern terms", "modern terms, shifting"]),
    Case("dam break inviscid (nu = 0, no AV)", "scenes/dam_break_obstacle_2d.toml",
         ["water.kinematic_viscosity=0"], models=["baseline", "predictor-corrector", "two-step Verlet", "delta-SPH 0.1"]),
    Case("wall impact, 5 s, closed tank", "scenes/wall_impact_2d.toml",
         ["end_time=5", "tank.open_top=false"], criteria=conservation),
    Case("still water 2D, 20 s, Adami walls", "tests/scenes/still_water_adami_2d.toml", ["end_time=20"],
         models=["modern terms", "modern terms, two-step Verlet", "modern terms, shifting"], criteria=still_water(depth=0.2, sensor_depth=0.15)),
    Case("wall impact, 5 s, closed tank, modern preset", "scenes/wall_impact_2d_modern.toml",
         ["end_time=5", "tank.open_top=false"], models=["as written", "two-step Verlet"], criteria=conservation),
    Case("tall column 3D, 20 mm", "scenes/tall_column_3d.toml", models=["baseline"]),
    Case("tall column 3D, 13.3 mm", "scenes/tall_column_3d.toml", ["particle_spacing=0.0133"],
         models=["baseline"]),
]
