// SPDX-License-Identifier: BSD-3-Clause
// How a rate pass finds its neighbours ([neighbours] search, skin) and visits its pairs
// ([neighbours] pair_evaluation): the same pairs either way, summed in another order.
#pragma once

#include "core/vec.hpp"
#include "neighbours/pair_evaluation.hpp"

namespace surge {

enum class NeighbourSearch {
    cells,         // every pass searches the cell lists, rebuilt with the fluid's sort each step
    verlet_lists,  // lists with a skin, rebuilt when a particle has moved skin / 2 (solver/verlet_lists.hpp)
};

struct NeighbourChoice {
    PairEvaluation pairs = PairEvaluation::per_particle;
    NeighbourSearch search = NeighbourSearch::cells;
    Real skin = 0.1;  // verlet_lists: the skin as a fraction of the support radius 2h [-]
};

}  // namespace surge
