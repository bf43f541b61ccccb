// SPDX-License-Identifier: BSD-3-Clause
// The cell list finds exactly the pairs a brute-force N^2 search finds, on random particles and on
// particles placed exactly on cell edges, in 2D and 3D; and its order is a permutation sorted by cell.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "neighbours/cell_list.hpp"

namespace surge {
namespace {

template <int Dim>
std::set<std::pair<Index, Index>> brute_force(const std::vector<Vec<Dim>>& x, double radius) {
    std::set<std::pair<Index, Index>> pairs;
    for (Index i = 0; i < Index(x.size()); ++i)
        for (Index j = 0; j < Index(x.size()); ++j)
            if (i != j && (x[i] - x[j]).squaredNorm() < radius * radius) pairs.insert({i, j});
    return pairs;
}

template <int Dim>
std::set<std::pair<Index, Index>> with_cells(const std::vector<Vec<Dim>>& x, double radius, const CellGrid<Dim>& g) {
    CellList<Dim> cells;
    cells.build(g, x);
    std::set<std::pair<Index, Index>> pairs;
    for (Index i = 0; i < Index(x.size()); ++i)
        cells.for_each_candidate(x[i], [&](Index k) {
            const Index j = cells.order()[k];
            if (i != j && (x[i] - x[j]).squaredNorm() < radius * radius) pairs.insert({i, j});
        });
    return pairs;
}

template <int Dim>
void check(int n, bool on_edges, int subdivisions) {
    std::mt19937 rng(42 + Dim);
    const double radius = 0.1;
    std::uniform_real_distribution<double> u(-0.05, 1.0);  // some particles outside the grid: clamped
    std::uniform_int_distribution<int> node(0, 20);
    std::vector<Vec<Dim>> x(n);
    for (auto& p : x)
        for (int a = 0; a < Dim; ++a) p[a] = on_edges ? node(rng) * 0.5 * radius : u(rng);  // every cell edge
    const auto g = CellGrid<Dim>::covering(Vec<Dim>::Zero(), Vec<Dim>::Constant(0.95), on_edges ? radius * (1.0 + 1e-12) : radius, subdivisions);
    // On a lattice of spacing radius / 2, pairs exactly one radius apart decide whether edges are handled.
    const double search = on_edges ? radius * (1.0 + 1e-12) : radius;
    const auto expected = brute_force(x, search);
    const auto found = with_cells(x, search, g);
    EXPECT_FALSE(expected.empty());
    EXPECT_EQ(found, expected);
}

TEST(CellList, MatchesBruteForceRandom2D) {
    check<2>(1500, false, 1);
    check<2>(1500, false, 2);
}
TEST(CellList, MatchesBruteForceRandom3D) {
    check<3>(1500, false, 1);
    check<3>(1500, false, 2);
}
TEST(CellList, MatchesBruteForceOnCellEdges2D) {
    check<2>(400, true, 1);
    check<2>(400, true, 2);
}
TEST(CellList, MatchesBruteForceOnCellEdges3D) {
    check<3>(800, true, 1);
    check<3>(800, true, 2);
}

TEST(CellList, OrderIsAPermutationSortedByCell) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Vec<2>> x(500);
    for (auto& p : x) p = Vec<2>(u(rng), u(rng));
    const auto g = CellGrid<2>::covering(Vec<2>::Zero(), Vec<2>::Ones(), 0.07);
    CellList<2> cells;
    cells.build(g, x);
    std::vector<Index> sorted = cells.order();
    for (std::size_t k = 1; k < sorted.size(); ++k) EXPECT_LE(g.cell_of(x[sorted[k - 1]]), g.cell_of(x[sorted[k]]));
    std::sort(sorted.begin(), sorted.end());
    for (Index k = 0; k < Index(sorted.size()); ++k) EXPECT_EQ(sorted[k], k);
    EXPECT_EQ(cells.cell_start().back(), Index(x.size()));
}

}  // namespace
}  // namespace surge
