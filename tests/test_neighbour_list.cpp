// SPDX-License-Identifier: BSD-3-Clause
// Neighbour lists (neighbours/neighbour_list.hpp): the rows are exactly the pairs within the list radius
// (an N^2 oracle), half rows the later partner only, and so is their reach; the rows do not depend on the
// thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <vector>

#include "neighbours/cell_list.hpp"
#include "neighbours/neighbour_list.hpp"
#include "support/sorted_cloud.hpp"

namespace surge {
namespace {

using test::sorted_cloud;

template <int Dim>
void expect_rows_are_the_oracles(bool half) {
    const Real radius = Dim == 2 ? 0.13 : 0.16;  // about 37 (2D) and 34 (3D) neighbours inside the box
    CellList<Dim> cells;
    const auto x = sorted_cloud<Dim>(Dim == 2 ? 700 : 2000, 7, radius, cells);
    NeighbourList<Dim> list;
    const Index n = static_cast<Index>(x.size());
    list.build(x.data(), n, cells.ranges(), radius, [&](Index i, Index j) { return !half || j > i; });
    ASSERT_EQ(list.rows(), n);
    long pairs = 0;
    Index reach = 0;  // one past the largest partner of rows 0 .. i
    for (Index i = 0; i < n; ++i) {
        std::vector<Index> row(list.neighbours() + list.row_start()[i], list.neighbours() + list.row_start()[i + 1]);
        std::sort(row.begin(), row.end());
        std::vector<Index> oracle;
        for (Index j = 0; j < n; ++j)
            if ((x[i] - x[j]).norm() < radius && (!half || j > i)) oracle.push_back(j);
        ASSERT_EQ(row, oracle) << "row " << i;
        if (!oracle.empty()) reach = std::max(reach, oracle.back() + 1);
        ASSERT_EQ(list.reach()[i], reach) << "row " << i;
        pairs += static_cast<long>(oracle.size());
    }
    EXPECT_GT(pairs, 5L * n) << "the cloud is too sparse to test anything";
}

TEST(NeighbourList, RowsAreTheNSquaredOraclesPairs2D) { expect_rows_are_the_oracles<2>(false); }
TEST(NeighbourList, RowsAreTheNSquaredOraclesPairs3D) { expect_rows_are_the_oracles<3>(false); }
TEST(NeighbourList, HalfRowsHoldTheLaterPartnerOnly2D) { expect_rows_are_the_oracles<2>(true); }
TEST(NeighbourList, HalfRowsHoldTheLaterPartnerOnly3D) { expect_rows_are_the_oracles<3>(true); }

TEST(NeighbourList, TheSameRowsOnAnyThreadCount) {
    CellList<3> cells;
    const auto x = sorted_cloud<3>(900, 3, 0.13, cells);
    auto rows = [&](int threads) {
        const int before = omp_get_max_threads();
        omp_set_num_threads(threads);
        NeighbourList<3> list;
        list.build(x.data(), static_cast<Index>(x.size()), cells.ranges(), 0.13, [](Index, Index) { return true; });
        omp_set_num_threads(before);
        return std::vector<Index>(list.neighbours(), list.neighbours() + list.size());
    };
    EXPECT_EQ(rows(1), rows(2));
}

}  // namespace
}  // namespace surge
