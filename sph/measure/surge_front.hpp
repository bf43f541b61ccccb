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

#include <algorithm>

#include "measure/fluid_view.hpp"
#include "scene/scene.hpp"

namespace surge {

struct SurgeFrontParams {
    SurgeFrontSpec spec;
    double floor;          // [m]
    double support_radius; // [m]
    double spacing;        // dx [m]
};

// Particle i's claim to the front: x_i + dx/2 when it qualifies and lies beyond `beyond`, else -inf
// (a particle that cannot move the front past `beyond` is not counted, which saves its neighbours).
template <int Dim>
SURGE_HD double front_candidate(const FluidView<Dim>& f, const SurgeFrontParams& p, Index i, double beyond) {
    const int up = Dim - 1;
    const double none = -std::numeric_limits<double>::infinity();
    if (f.x[i][up] - p.floor >= p.spec.height || f.x[i][0] + 0.5 * p.spacing <= beyond) return none;
    const double reach2 = p.support_radius * p.support_radius;
    int neighbours = 0;
    f.cells.for_each_candidate(f.x[i], [&](Index j) {
        if (j != i && (f.x[i] - f.x[j]).squaredNorm() < reach2) ++neighbours;
    });
    return neighbours >= p.spec.min_neighbours ? f.x[i][0] + 0.5 * p.spacing : none;
}

// The front from the largest candidate: nan when no particle qualifies.
SURGE_HD double front_or_nan(double largest) {
    return largest > -std::numeric_limits<double>::infinity() ? largest : std::numeric_limits<double>::quiet_NaN();
}

// Each thread keeps its own running maximum over its particles; the largest of them is the serial
// loop's maximum exactly (a maximum does not depend on the order it is taken in).
template <int Dim>
double surge_front(const FluidView<Dim>& f, const SurgeFrontParams& p) {
    double front = -std::numeric_limits<double>::infinity();
#pragma omp parallel
    {
        double mine = -std::numeric_limits<double>::infinity();
#pragma omp for schedule(static) nowait
        for (Index i = 0; i < f.n; ++i) mine = std::max(mine, front_candidate(f, p, i, mine));
#pragma omp critical(surge_front)
        front = std::max(front, mine);
    }
    return front_or_nan(front);
}

}  // namespace surge
