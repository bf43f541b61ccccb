// SPDX-License-Identifier: BSD-3-Clause
// A random cloud of points sorted into cell order, for the neighbour-list tests.
#pragma once

#include <random>
#include <vector>

#include "neighbours/cell_list.hpp"

namespace surge::test {

// n random positions in the unit box, sorted into the cell order of a grid for `radius`, with its list.
template <int Dim>
std::vector<Vec<Dim>> sorted_cloud(int n, unsigned seed, Real radius, CellList<Dim>& cells) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<Real> u(0.0, 1.0);
    std::vector<Vec<Dim>> x(n);
    for (auto& p : x)
        for (int a = 0; a < Dim; ++a) p[a] = u(rng);
    const auto grid = CellGrid<Dim>::covering(Vec<Dim>::Zero(), Vec<Dim>::Ones(), radius);
    cells.build(grid, x);
    std::vector<Vec<Dim>> sorted;
    for (Index k : cells.order()) sorted.push_back(x[k]);
    cells.build(grid, sorted);
    return sorted;
}

}  // namespace surge::test
