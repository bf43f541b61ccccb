// SPDX-License-Identifier: BSD-3-Clause
// Start-up warnings: Mach number, h/dx, resolution of obstacles and gaps, step count.
#include "solver/startup_checks.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace surge {

namespace {

constexpr int min_particles_across = 4;

std::string fmt(double v) {
    std::ostringstream s;
    s.precision(3);
    s << v;
    return s.str();
}

}  // namespace

std::vector<std::string> startup_warnings(const Scene& s, const StartupFacts& f) {
    std::vector<std::string> w;
    const int d = s.dimensions;
    const double dx = s.particle_spacing;
    const double mach = std::sqrt(2.0 * s.gravity * f.H) / f.c0;
    if (mach > 0.1 + 1e-9)
        w.push_back("Mach number sqrt(2 g H) / c0 = " + fmt(mach) +
                    " is above 0.1: density errors grow as Ma^2; raise equation_of_state.sound_speed");
    const double ratio = s.physics.smoothing_length_ratio;
    if (ratio < 1.0 || ratio > 2.0)
        w.push_back("h/dx = " + fmt(ratio) + " is outside 1.0-2.0: too few neighbours below, needless cost and smoothing above");
    const char* axis = "xyz";
    for (const Obstacle& o : s.obstacles)
        for (int a = 0; a < d; ++a) {
            const double across = (o.hi[a] - o.lo[a]) / dx;
            if (across < min_particles_across)
                w.push_back("obstacle '" + o.name + "' is " + fmt(across) + " spacings across in " + axis[a] +
                            " (fewer than " + std::to_string(min_particles_across) + ")");
            // Gaps to the tank walls on this axis (a face flush with a wall is no gap).
            for (const double gap : {o.lo[a], s.tank_size[a] - o.hi[a]})
                if (gap > 1e-12 && gap / dx < min_particles_across && !(a == d - 1 && gap == s.tank_size[a] - o.hi[a]))
                    w.push_back("obstacle '" + o.name + "' leaves a gap of " + fmt(gap / dx) + " spacings to the tank wall in " +
                                axis[a] + " (fewer than " + std::to_string(min_particles_across) + ")");
        }
    // Its first-order steps amplify an undamped oscillation (solver/two_step_verlet.hpp); the paper's
    // nu alone does not damp the acoustic modes they feed.
    const bool viscous = s.physics.artificial_viscosity && s.physics.artificial_viscosity->alpha > 0;
    if (s.time_stepping.scheme == TimeScheme::two_step_verlet && !viscous &&
        s.physics.density_diffusion == DensityDiffusionKind::none)
        w.push_back("time_stepping.scheme = \"two_step_verlet\" with neither artificial viscosity nor density diffusion: "
                    "its first-order steps feed undamped acoustic oscillations (still water gained 13 % of its energy "
                    "in 3 s, stability/README.md); add [artificial_viscosity] alpha = 0.01 or use \"verlet\"");
    const double dt0 = s.time_stepping.courant * f.h / f.c0;
    const double steps = s.end_time / dt0;
    if (steps > 1e7)
        w.push_back("about " + fmt(steps) + " time steps at the acoustic limit dt = " + fmt(dt0) +
                    " s: the run may not finish in reasonable time");
    return w;
}

}  // namespace surge
