// SPDX-License-Identifier: BSD-3-Clause
// The two-step Verlet's update (solver/two_step_verlet.hpp) on states whose answer is known, and its
// history following the fluid through the sort and the removal of particles.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "solver/two_step_verlet.hpp"

namespace surge {
namespace {

const Tait water(TaitParams{1000.0, 20.0, 7.0, 0.0, true});  // no free-surface flag: rho is what the update makes it

FluidParticles<2> one_particle() {
    FluidParticles<2> f;
    f.push_back(Vec<2>(0.1, 0.5), 1000.0, 0.01);
    return f;
}

// Under a constant acceleration the centred update over dt_{n-1} + dt_n is exact, whatever the step
// sizes: v = a t and x = x0 + a t^2 / 2. With DualSPHysics' 2 dt_n it would not be, once dt changes.
TEST(TwoStepVerlet, FallsFreelyExactlyWhileTheStepChanges) {
    FluidParticles<2> f = one_particle();
    TwoStepHistory<2> h{f.v, f.rho, 0.0};
    std::vector<FluidRates<2>> r(1);
    r[0].dv_dt = Vec<2>(0.0, -9.81);
    r[0].drho_dt = 50.0;  // a constant d rho/dt, integrated exactly as well
    double t = 0;
    for (int k = 0; k < 200; ++k) {
        const double dt = 1e-3 * (1.0 + 0.5 * std::sin(0.3 * k));
        two_step_update(water, f, h, r, dt, k % 40 == 0);
        t += dt;
    }
    EXPECT_NEAR(f.v[0].y(), -9.81 * t, 1e-12);
    EXPECT_NEAR(f.x[0].y(), 0.5 - 0.5 * 9.81 * t * t, 1e-12);
    EXPECT_NEAR(f.x[0].x(), 0.1, 1e-15);
    EXPECT_NEAR(f.rho[0], 1000.0 + 50.0 * t, 1e-9);
    EXPECT_EQ(f.p[0], water.pressure(f.rho[0]));
}

// The step before is kept: after one step h holds the state it started from, and a first-order step
// ignores it.
TEST(TwoStepVerlet, KeepsTheStepBeforeAndTheFirstOrderStepIgnoresIt) {
    FluidParticles<2> f = one_particle();
    f.v[0] = Vec<2>(1.0, 0.0);
    TwoStepHistory<2> h{{Vec<2>(-7.0, 3.0)}, {1234.0}, 0.5};  // nonsense a first-order step must not read
    std::vector<FluidRates<2>> r(1);
    r[0].dv_dt = Vec<2>(2.0, 0.0);
    r[0].xsph_dv = Vec<2>(0.25, 0.0);
    two_step_update(water, f, h, r, 0.1, true);
    EXPECT_DOUBLE_EQ(f.v[0].x(), 1.0 + 0.1 * 2.0);
    EXPECT_DOUBLE_EQ(f.x[0].x(), 0.1 + 0.1 * (1.0 + 0.25) + 0.5 * 0.01 * 2.0);
    EXPECT_EQ(f.rho[0], 1000.0);
    EXPECT_EQ(h.v[0], Vec<2>(1.0, 0.0));
    EXPECT_EQ(h.rho[0], 1000.0);
    EXPECT_EQ(h.dt, 0.1);
    two_step_update(water, f, h, r, 0.2, false);  // centred: from v^{n-1} = 1 over 0.1 + 0.2
    EXPECT_DOUBLE_EQ(f.v[0].x(), 1.0 + 0.3 * 2.0);
    EXPECT_DOUBLE_EQ(h.v[0].x(), 1.2);
}

// v^{n-1} and rho^{n-1} stay with their particle when the fluid is sorted and when particles leave.
TEST(TwoStepVerlet, HistoryFollowsTheSortAndTheRemoval) {
    FluidParticles<2> f;
    for (int k = 0; k < 6; ++k) f.push_back(Vec<2>(0.1 * k, 0.0), 1000.0 + k, 0.01);
    TwoStepHistory<2> h;
    for (int k = 0; k < 6; ++k) {
        h.v.push_back(Vec<2>(k, -k));
        h.rho.push_back(2000.0 + k);
    }
    const std::vector<Index> order = {4, 0, 5, 2, 1, 3};
    f.permute(order);
    h.permute(order);
    const std::vector<char> keep = {1, 0, 1, 1, 0, 1};
    f.keep_only(keep);
    h.keep_only(keep);
    ASSERT_EQ(f.size(), 4);
    ASSERT_EQ(h.v.size(), 4u);
    ASSERT_EQ(h.rho.size(), 4u);
    for (Index i = 0; i < f.size(); ++i) {
        EXPECT_EQ(h.v[i], Vec<2>(f.id[i], -f.id[i])) << i;
        EXPECT_EQ(h.rho[i], 2000.0 + f.id[i]) << i;
        EXPECT_EQ(f.rho[i], 1000.0 + f.id[i]) << i;
    }
}

}  // namespace
}  // namespace surge
