// SPDX-License-Identifier: BSD-3-Clause
// The gauges read on every thread (sph/measure/gauge_reader.hpp) against WaterGauge::read, gauge by
// gauge on one thread: the same bits on any thread count, and the depth of a still block.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>
#include <random>
#include <vector>

#include "kernels/cubic_spline.hpp"
#include "measure/gauge_reader.hpp"

namespace surge {
namespace {

struct Block {
    FluidParticles<2> f;
    CellList<2> cells;
};

// A jittered block of water 0.1 m wide and `depth` deep, at rho0 = 1000 kg/m^3 within a few per mille.
Block water(double dx, double depth, unsigned seed, double support) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> jitter(-0.2 * dx, 0.2 * dx), rho(998.0, 1002.0);
    Block b;
    const int columns = static_cast<int>(0.1 / dx + 0.5), rows = static_cast<int>(depth / dx + 0.5);
    for (int a = 0; a < columns; ++a)
        for (int c = 0; c < rows; ++c)
            b.f.push_back(Vec<2>((a + 0.5) * dx + jitter(rng), (c + 0.5) * dx + jitter(rng)), rho(rng), 1000.0 * dx * dx);
    const auto grid = CellGrid<2>::covering(Vec<2>(-0.05, -0.05), Vec<2>(0.2, 0.3), support);
    b.cells.build(grid, b.f.x);
    b.f.permute(b.cells.order());
    b.cells.adopt_sorted();
    return b;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(GaugeReader, ReadsWhatEachGaugeReadsToTheBitOnAnyThreadCount) {
    const double dx = 0.002, depth = 0.06;
    const CubicSpline<2> kernel(1.3 * dx);
    std::vector<WaterGauge<2>> gauges;
    for (double x : {0.05, 0.0999, 0.15}) {  // inside, at the block's edge, dry
        WaterGauge<2> g;
        g.base = Vec<2>(x, 0.0);
        g.top = 0.25;
        gauges.push_back(g);
    }
    const int threads_before = omp_get_max_threads();
    for (unsigned seed : {1u, 2u}) {
        const Block b = water(dx, depth, seed, kernel.support_radius());
        const FluidView<2> f = view_of(b.f, b.cells);
        GaugeReader<2> reader(kernel, gauges);
        for (int threads : {1, 2, 3}) {
            omp_set_num_threads(threads);
            std::vector<double> H;
            reader.read(kernel, f, H);
            ASSERT_EQ(H.size(), gauges.size());
            for (std::size_t g = 0; g < gauges.size(); ++g)
                EXPECT_TRUE(same_bits(H[g], gauges[g].read(kernel, f)))
                    << "gauge " << g << ", " << threads << " threads, seed " << seed << ": " << H[g] << " against "
                    << gauges[g].read(kernel, f);
            EXPECT_NEAR(H[0], depth, 0.02 * depth) << "the still block's depth";
            EXPECT_EQ(H[2], 0.0) << "a gauge beyond the water";
        }
    }
    omp_set_num_threads(threads_before);
}

TEST(GaugeReader, WithoutGaugesReadsNothing) {
    const CubicSpline<2> kernel(0.0026);
    const Block b = water(0.002, 0.02, 3u, kernel.support_radius());
    GaugeReader<2> reader(kernel, {});
    std::vector<double> H{1.0};
    reader.read(kernel, view_of(b.f, b.cells), H);
    EXPECT_EQ(H, std::vector<double>{1.0});
}

}  // namespace
}  // namespace surge
