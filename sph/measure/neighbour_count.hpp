// SPDX-License-Identifier: BSD-3-Clause
// Neighbours per fluid particle at the current state: the sources within the kernel support
// (|r_ij| < 2h), the particle itself included, as the pair passes see them (fluid, mirrored ghosts,
// wall dummies), and the fluid ones among them. What `--profile` prints, so that a speed comparison
// with another code can be made at a counted, not an estimated, neighbour number.
#pragma once

#include "neighbours/cell_list.hpp"
#include "particles/fluid_particles.hpp"

namespace surge {

struct NeighbourCount {
    double mean = 0;        // all sources [-]
    double mean_fluid = 0;  // fluid sources only [-]
};

// `sources` in `cells` order, with body < 0 for fluid; f the fluid particles.
template <int Dim>
NeighbourCount count_neighbours(const FluidParticles<Dim>& f, const SourceBlock<Dim>& sources, const CellList<Dim>& cells,
                                double support_radius) {
    const double support2 = support_radius * support_radius;
    long all = 0, fluid = 0;
#pragma omp parallel for reduction(+ : all, fluid)
    for (Index i = 0; i < f.size(); ++i) {
        cells.for_each_candidate(f.x[i], [&](Index j) {
            if ((f.x[i] - sources.x[j]).squaredNorm() >= support2) return;
            ++all;
            if (sources.body[j] < 0) ++fluid;
        });
    }
    const double n = f.size() > 0 ? static_cast<double>(f.size()) : 1.0;
    return {all / n, fluid / n};
}

}  // namespace surge
