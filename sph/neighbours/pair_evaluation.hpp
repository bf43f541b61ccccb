// SPDX-License-Identifier: BSD-3-Clause
// How a rate pass visits its pairs ([neighbours] pair_evaluation): the same terms either way, summed in
// another order (solver/pairwise_rates.hpp).
#pragma once

namespace surge {

enum class PairEvaluation {
    per_particle,  // each particle sums its own neighbours: every fluid pair evaluated twice, once from each side
    once,          // each fluid pair evaluated once and added to both particles (solver/pairwise_rates.hpp)
};

}  // namespace surge
