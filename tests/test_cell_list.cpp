// SPDX-License-Identifier: BSD-3-Clause
// The cell list finds exactly the pairs a brute-force N^2 search finds, on random particles and on
// particles placed exactly on cell edges, in 2D and 3D; its order is a permutation sorted by cell; and
// the neighbour count --profile prints is the N^2 count.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include <omp.h>

#include "measure/neighbour_count.hpp"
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

// The ordered candidate slots of each query, as particle indices: what a neighbour loop sees, in its order.
template <int Dim>
std::vector<std::vector<Index>> candidate_sequences(const CellList<Dim>& cells, const std::vector<Vec<Dim>>& queries) {
    std::vector<std::vector<Index>> seq(queries.size());
    for (std::size_t q = 0; q < queries.size(); ++q)
        cells.for_each_candidate(queries[q], [&](Index k) { seq[q].push_back(cells.order()[k]); });
    return seq;
}

TEST(CellList, ParallelBuildGivesTheSerialOrderForAnyThreadCount) {
    // Enough particles for the chunked count and scatter (n >= 2 * 4096).
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Vec<2>> x(30000);
    for (auto& p : x) p = Vec<2>(u(rng), 0.5 * u(rng));
    const auto g = CellGrid<2>::covering(Vec<2>::Zero(), Vec<2>::Ones(), 0.02);
    const int threads = omp_get_max_threads();
    omp_set_num_threads(1);
    CellList<2> serial;
    serial.build(g, x);
    for (int t : {2, 3, 4}) {
        omp_set_num_threads(t);
        CellList<2> parallel;
        parallel.build(g, x);
        EXPECT_EQ(parallel.order(), serial.order()) << t << " threads";
        EXPECT_EQ(parallel.cell_start(), serial.cell_start()) << t << " threads";
    }
    omp_set_num_threads(threads);
    std::vector<Index> sorted = serial.order();
    for (std::size_t k = 1; k < sorted.size(); ++k) EXPECT_LE(g.cell_of(x[sorted[k - 1]]), g.cell_of(x[sorted[k]]));
}

TEST(CellList, TheOccupiedBoxSeesWhatTheWholeGridSees) {
    // Particles in one corner of a large grid: queries inside, on the box edge, beyond it and outside
    // the grid see the candidates, in the order, that a brute force over the grid's cells gives.
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.2, 0.35);
    std::vector<Vec<2>> x(2000);
    for (auto& p : x) p = Vec<2>(u(rng), u(rng) - 0.1);
    const auto g = CellGrid<2>::covering(Vec<2>::Zero(), Vec<2>::Constant(2.0), 0.04);
    CellList<2> cells;
    cells.build(g, x);
    std::vector<Vec<2>> queries = {Vec<2>(0.3, 0.2), Vec<2>(0.19, 0.1), Vec<2>(0.36, 0.26), Vec<2>(0.4, 0.3),
                                   Vec<2>(1.5, 1.5), Vec<2>(-1.0, 0.2), Vec<2>(0.3, 9.0)};
    for (int k = 0; k < 40; ++k) queries.push_back(Vec<2>(u(rng) - 0.1, u(rng)));
    const auto seq = candidate_sequences(cells, queries);
    for (std::size_t q = 0; q < queries.size(); ++q) {
        // Expected: particles in the grid cells within reach, cell by cell in row-major order, ascending i.
        const auto c = g.coords(queries[q]);
        std::vector<std::pair<Index, Index>> by_cell;
        for (Index i = 0; i < Index(x.size()); ++i) {
            const auto ci = g.coords(x[i]);
            if (std::abs(ci[0] - c[0]) <= g.reach && std::abs(ci[1] - c[1]) <= g.reach) by_cell.push_back({g.linear(ci), i});
        }
        std::sort(by_cell.begin(), by_cell.end());
        std::vector<Index> expected;
        for (const auto& [cell, i] : by_cell) expected.push_back(i);
        EXPECT_EQ(seq[q], expected) << "query " << queries[q].transpose();
    }
    EXPECT_TRUE(seq[4].empty());
}

TEST(CellList, AdoptSortedIsWhatARebuildOfTheSortedCopyGives) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Vec<3>> x(12000);
    for (auto& p : x) p = Vec<3>(u(rng), u(rng), u(rng));
    const auto g = CellGrid<3>::covering(Vec<3>::Zero(), Vec<3>::Ones(), 0.1);
    CellList<3> cells;
    cells.build(g, x);
    std::vector<Vec<3>> sorted;
    for (Index k : cells.order()) sorted.push_back(x[k]);
    CellList<3> rebuilt;
    rebuilt.build(g, sorted);
    cells.adopt_sorted();
    EXPECT_EQ(cells.order(), rebuilt.order());
    EXPECT_EQ(cells.cell_start(), rebuilt.cell_start());
    EXPECT_EQ(candidate_sequences(cells, sorted), candidate_sequences(rebuilt, sorted));
}

}  // namespace
}  // namespace surge

namespace surge {
namespace {

// count_neighbours (what --profile prints) against an N^2 count: a 20 x 20 lattice (h = 1.3 dx, support
// 2.6 dx: 21 lattice points in reach of an interior particle) with the left column marked as ghosts.
TEST(NeighbourCount, IsTheBruteForceCount) {
    const double dx = 0.01, support = 2.6 * dx;
    FluidParticles<2> f;
    for (int a = 0; a < 20; ++a)
        for (int b = 0; b < 20; ++b) f.push_back(Vec<2>(a * dx, b * dx), 1000.0, 0.1);
    const auto grid = CellGrid<2>::covering(Vec<2>(-0.05, -0.05), Vec<2>(0.25, 0.25), support);
    CellList<2> cells;
    cells.build(grid, f.x);
    f.permute(cells.order());
    cells.adopt_sorted();
    SourceBlock<2> s;
    s.resize(f.size());
    for (Index k = 0; k < f.size(); ++k) {
        s.x[k] = f.x[k];
        s.body[k] = f.x[k][0] < 0.5 * dx ? 0 : -1;
    }
    long all = 0, fluid = 0;
    for (Index i = 0; i < f.size(); ++i)
        for (Index j = 0; j < f.size(); ++j)
            if ((f.x[i] - f.x[j]).squaredNorm() < support * support) {
                ++all;
                if (s.body[j] < 0) ++fluid;
            }
    const NeighbourCount n = count_neighbours(f, s, cells, support);
    EXPECT_DOUBLE_EQ(n.mean, double(all) / f.size());
    EXPECT_DOUBLE_EQ(n.mean_fluid, double(fluid) / f.size());
    EXPECT_LT(n.mean, 21.0);  // the edges have fewer
    EXPECT_GT(n.mean, 15.0);
}

}  // namespace
}  // namespace surge
