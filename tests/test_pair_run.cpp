// SPDX-License-Identifier: BSD-3-Clause
// solver/pair_run.hpp: a run hands on exactly the candidates within the support, in the order offered,
// over several fillings of the run, with the branching kernel's values to the bit.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>
#include <vector>

#include "pair_sample.hpp"
#include "solver/pair_run.hpp"

namespace surge {
namespace {

template <int Dim>
struct Handed {
    Index j;
    Vec<Dim> r_ij;
    Real r2;
    KernelAt<Real> k;
};

template <int Dim, class PhysicsT>
void expect_the_one_loop(const PhysicsT& phys, unsigned seed) {
    const Real support = phys.kernel.support_radius(), support2 = support * support;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<Real> u(-1.25 * support, 1.25 * support);
    const Vec<Dim> x_i = Vec<Dim>::Constant(0.3);
    std::vector<Vec<Dim>> x(120);
    for (Vec<Dim>& x_j : x)
        for (int a = 0; a < Dim; ++a) x_j[a] = x_i[a] + u(rng);
    x[5] = x_i;  // the self pair: r = 0, a zero gradient

    std::vector<Handed<Dim>> expected, handed;
    for (Index j = 0; j < static_cast<Index>(x.size()); ++j) {
        const Vec<Dim> r_ij = x_i - x[j];
        const Real r2 = r_ij.squaredNorm();
        if (r2 < support2) expected.push_back({j, r_ij, r2, kernel_at(phys, r2)});
    }
    PairRun<Dim> run(support2);
    const auto body = [&](Index j, const Vec<Dim>& r_ij, Real r2, const KernelAt<Real>& k) { handed.push_back({j, r_ij, r2, k}); };
    for (Index j = 0; j < static_cast<Index>(x.size()); ++j) {
        const Vec<Dim> r_ij = x_i - x[j];
        run.offer(phys, j, r_ij, r_ij.squaredNorm(), body);
    }
    run.flush(phys, body);

    ASSERT_GT(expected.size(), 16u);  // more than one run's worth
    ASSERT_LT(expected.size(), x.size());  // and some candidates left out
    ASSERT_EQ(handed.size(), expected.size());
    for (std::size_t n = 0; n < expected.size(); ++n) {
        EXPECT_EQ(handed[n].j, expected[n].j) << n;
        EXPECT_EQ(handed[n].r_ij, expected[n].r_ij) << n;
        EXPECT_EQ(std::bit_cast<std::uint64_t>(handed[n].r2), std::bit_cast<std::uint64_t>(expected[n].r2)) << n;
        EXPECT_EQ(std::bit_cast<std::uint64_t>(handed[n].k.grad_over_r), std::bit_cast<std::uint64_t>(expected[n].k.grad_over_r)) << n;
        EXPECT_EQ(std::bit_cast<std::uint64_t>(handed[n].k.W), std::bit_cast<std::uint64_t>(expected[n].k.W)) << n;
    }
}

TEST(PairRun, HandsOnTheOneLoopsPairsInOrderBaseline2D) {
    for (unsigned seed = 1; seed <= 20; ++seed) expect_the_one_loop<2>(baseline_physics<2>(), seed);
}

TEST(PairRun, HandsOnTheOneLoopsPairsInOrderModern3D) {
    for (unsigned seed = 1; seed <= 20; ++seed) expect_the_one_loop<3>(modern_physics<3>(), seed);
}

}  // namespace
}  // namespace surge
