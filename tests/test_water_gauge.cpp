// SPDX-License-Identifier: BSD-3-Clause
// The water gauge read with its column's points shared among threads gives read()'s bits, and reads
// the depth of a still block of water.
#include <gtest/gtest.h>

#include <random>

#include <omp.h>

#include "kernels/cubic_spline.hpp"
#include "measure/water_gauge.hpp"
#include "neighbours/cell_list.hpp"
#include "particles/fluid_particles.hpp"

namespace surge {
namespace {

TEST(WaterGauge, ReadInParallelIsReadToTheBit) {
    const double dx = 0.005, depth = 0.2, rho0 = 1000.0;
    const CubicSpline<2> kernel(1.3 * dx);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> jitter(-0.1 * dx, 0.1 * dx);
    FluidParticles<2> f;
    for (double y = 0.5 * dx; y < depth; y += dx)
        for (double x = 0.5 * dx; x < 0.3; x += dx) f.push_back(Vec<2>(x + jitter(rng), y + jitter(rng)), rho0, rho0 * dx * dx);
    const auto grid = CellGrid<2>::covering(Vec<2>(-0.05, -0.05), Vec<2>(0.35, 0.45), kernel.support_radius());
    CellList<2> cells;
    cells.build(grid, f.x);
    f.permute(cells.order());
    cells.adopt_sorted();
    const FluidView<2> view = view_of(f, cells);
    const WaterGauge<2> gauge{Vec<2>(0.1234, 0.0), 0.4};
    const double serial = gauge.read(kernel, view);
    EXPECT_NEAR(serial, depth, 0.03 * depth) << "the gauge must see the water to test anything";
    const int threads = omp_get_max_threads();
    std::vector<Vec<2>> points;
    std::vector<double> sums;
    for (int t : {1, 2, 3}) {
        omp_set_num_threads(t);
        EXPECT_EQ(read_in_parallel(gauge, kernel, view, points, sums), serial) << t << " threads";
    }
    omp_set_num_threads(threads);
    EXPECT_GT(points.size(), 200u);  // (2h + 0.4 m) / (h/4): 254 points, shared among the threads
}

}  // namespace
}  // namespace surge
