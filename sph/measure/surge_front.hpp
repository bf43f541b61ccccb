// SPDX-License-Identifier: BSD-3-Clause
// Surge front: the largest x the fluid reaches along the floor (Martin & Moyce 1952's Z = x_front / a).
//
//   x_front = max { x_i + dx/2 : z_i < height, i has >= k fluid neighbours within the support }
//
// dx/2 puts the front at the edge of the particle's volume, so at t = 0 it equals the column width.
// The neighbour count drops detached droplets running ahead of the bulk.
#pragma once

#include <cmath>
#include <limits>

#include "neighbours/cell_list.hpp"
#include "particles/fluid_particles.hpp"
#include "scene/scene.hpp"

namespace surge {

struct SurgeFrontParams {
    SurgeFrontSpec spec;
    double floor;          // [m]
    double support_radius; // [m]
    double spacing;        // dx [m]
};

// `cells` must index f directly (fluid kept in cell order).
template <int Dim>
double surge_front(const FluidParticles<Dim>& f, const CellList<Dim>& cells, const SurgeFrontParams& p) {
    const int up = Dim - 1;
    const double reach2 = p.support_radius * p.support_radius;
    double front = -std::numeric_limits<double>::infinity();
    for (Index i = 0; i < f.size(); ++i) {
        if (f.x[i][up] - p.floor >= p.spec.height || f.x[i][0] + 0.5 * p.spacing <= front) continue;
        int neighbours = 0;
        cells.for_each_candidate(f.x[i], [&](Index j) {
            if (j != i && (f.x[i] - f.x[j]).squaredNorm() < reach2) ++neighbours;
        });
        if (neighbours >= p.spec.min_neighbours) front = f.x[i][0] + 0.5 * p.spacing;
    }
    return std::isfinite(front) ? front : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace surge
