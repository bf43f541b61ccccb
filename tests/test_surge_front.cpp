// SPDX-License-Identifier: BSD-3-Clause
// The surge front (sph/measure/surge_front.hpp) against an N^2 oracle that counts every particle's
// neighbours and skips none: the threads' running maxima must give the serial loop's front exactly.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <limits>
#include <random>

#include "measure/surge_front.hpp"

namespace surge {
namespace {

struct Cloud {
    FluidParticles<2> f;
    CellList<2> cells;
};

// A jittered block of fluid 0.1 m wide and a few scattered droplets ahead of it, in cell order.
Cloud dam_break_like(double dx, unsigned seed, double support) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> jitter(-0.2 * dx, 0.2 * dx), ahead(0.12, 0.3);
    Cloud c;
    for (int a = 0; a < 50; ++a)
        for (int b = 0; b < 30; ++b) c.f.push_back(Vec<2>((a + 0.5) * dx + jitter(rng), (b + 0.5) * dx + jitter(rng)), 1000.0, 0.1);
    for (int k = 0; k < 12; ++k) c.f.push_back(Vec<2>(ahead(rng), 0.002 + 0.001 * k), 1000.0, 0.1);
    const auto grid = CellGrid<2>::covering(Vec<2>(-0.05, -0.05), Vec<2>(0.35, 0.35), support);
    c.cells.build(grid, c.f.x);
    c.f.permute(c.cells.order());
    c.cells.adopt_sorted();
    return c;
}

double oracle(const FluidParticles<2>& f, const SurgeFrontParams& p) {
    double front = -std::numeric_limits<double>::infinity();
    for (Index i = 0; i < f.size(); ++i) {
        if (f.x[i][1] - p.floor >= p.spec.height) continue;
        int n = 0;
        for (Index j = 0; j < f.size(); ++j)
            if (j != i && (f.x[i] - f.x[j]).squaredNorm() < p.support_radius * p.support_radius) ++n;
        if (n >= p.spec.min_neighbours) front = std::max(front, f.x[i][0] + 0.5 * p.spacing);
    }
    return front;
}

TEST(SurgeFront, IsTheOraclesOnAnyThreadCount) {
    const double dx = 0.002, support = 2.6 * dx;
    const int threads_before = omp_get_max_threads();
    for (unsigned seed : {1u, 2u, 3u}) {
        const Cloud c = dam_break_like(dx, seed, support);
        for (double height : {0.01, 0.0005}) {  // 0.0005: below every particle, no front
            const SurgeFrontParams p{SurgeFrontSpec{height, 4}, 0.0, support, dx};
            const double expected = oracle(c.f, p);
            for (int threads : {1, 2, 3}) {
                omp_set_num_threads(threads);
                const double front = surge_front(view_of(c.f, c.cells), p);
                if (std::isinf(expected)) EXPECT_TRUE(std::isnan(front)) << threads << " threads, seed " << seed;
                else EXPECT_EQ(front, expected) << threads << " threads, seed " << seed;
            }
        }
    }
    omp_set_num_threads(threads_before);
}

}  // namespace
}  // namespace surge
