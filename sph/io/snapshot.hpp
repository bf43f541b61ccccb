// SPDX-License-Identifier: BSD-3-Clause
// A particle snapshot in output form: 3-component positions and velocities (z = 0 in 2D), SI units.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace surge {

// Particle kinds in the output `kind` field (documented in docs/results-layout.md).
enum class ParticleKind : std::int32_t { fluid = 0, free_surface = 1, wall = 2 };

struct Snapshot {
    double time = 0;                              // [s]
    std::vector<std::array<double, 3>> position;  // [m]
    std::vector<std::array<double, 3>> velocity;  // [m/s]
    std::vector<double> density;                  // [kg/m^3]
    std::vector<double> pressure;                 // [Pa]
    std::vector<std::int32_t> kind;
    std::vector<std::int64_t> id;
};

}  // namespace surge
