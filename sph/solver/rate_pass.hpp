// SPDX-License-Identifier: BSD-3-Clause
// One rate pass: the rates of every fluid particle of f over a neighbourhood, each particle summing its
// own neighbours in parallel (solver/fluid_rates.hpp), or each fluid pair evaluated once for both
// particles (solver/pairwise_rates.hpp) when `pairwise` is given.
#pragma once

#include <omp.h>

#include <vector>

#include "solver/fluid_rates.hpp"
#include "solver/pairwise_rates.hpp"

namespace surge {

// Over the cell lists; origin[k]: the fluid particle source slot k was copied from.
template <RatesOf What, class PhysicsT, int Dim = PhysicsT::dim>
void rate_pass(const PhysicsT& phys, const FluidParticles<Dim>& f, const Neighbourhood<Dim>& nb, const std::vector<Index>& origin,
               PairwiseRates<PhysicsT>* pairwise, std::vector<FluidRates<Dim>>& rates) {
    const Index n = f.size();
    rates.resize(n);
    if (pairwise) return pairwise->template evaluate<What>(phys, f, nb, origin, rates);
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) rates[i] = fluid_rates<PhysicsT, What>(phys, particle_ref(f, i), nb);
}

// Over Verlet lists (solver/verlet_lists.hpp).
template <RatesOf What, class PhysicsT, int Dim = PhysicsT::dim>
void rate_pass(const PhysicsT& phys, const FluidParticles<Dim>& f, const ListedNeighbourhood<Dim>& nb,
               PairwiseRates<PhysicsT>* pairwise, std::vector<FluidRates<Dim>>& rates) {
    const Index n = f.size();
    rates.resize(n);
    if (pairwise) return pairwise->template evaluate<What>(phys, f, nb, rates);
    // Dynamic: the particles that still search the walls lie together in cell order (the floor's rows
    // first), so equal static shares are unequal work. Each rate is its particle's alone: the same bits.
#pragma omp parallel for schedule(dynamic, 256)
    for (Index i = 0; i < n; ++i) rates[i] = fluid_rates<PhysicsT, What>(phys, i, particle_ref(f, i), nb);
}

}  // namespace surge
