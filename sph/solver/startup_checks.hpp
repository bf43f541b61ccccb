// SPDX-License-Identifier: BSD-3-Clause
// Warnings, before a run starts, about scene parameters outside known-safe ranges.
#pragma once

#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace surge {

struct StartupFacts {
    double h;    // smoothing length [m]
    double c0;   // sound speed [m/s]
    double H;    // initial water depth [m]
};

// Known-safe ranges: Mach number sqrt(2 g H) / c0 <= 0.1 (density errors ~ Ma^2 <= 1%, Monaghan 1994);
// 1 <= h/dx <= 2; at least 4 particles across every obstacle and every gap between solids; fewer than
// 1e7 time steps at the initial acoustic limit.
std::vector<std::string> startup_warnings(const Scene& scene, const StartupFacts& facts);

}  // namespace surge
