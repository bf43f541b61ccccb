// SPDX-License-Identifier: BSD-3-Clause
// The pair terms written once in arithmetic T (core/arithmetic.hpp): SmallVec does Eigen's operations
// in Eigen's order, so a term gives the same bits through either; and the whole pair sum in float
// agrees with double to float's precision, for the baseline and the modern physics, in 2D and 3D
// (the FP32 tolerance that a device's float kernels are held to, issue 14).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "pair_sample.hpp"

namespace surge {
namespace {

template <int Dim>
void expect_smallvec_is_eigen(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-3, 3);
    for (int n = 0; n < 10000; ++n) {
        Vec<Dim> a, b;
        SmallVec<Dim, double> sa, sb;
        for (int d = 0; d < Dim; ++d) {
            sa[d] = a[d] = u(rng) * std::pow(10.0, u(rng));
            sb[d] = b[d] = u(rng) * std::pow(10.0, u(rng));
        }
        const double s = u(rng);
        ASSERT_EQ(sa.dot(sb), a.dot(b));
        ASSERT_EQ(sa.squaredNorm(), a.squaredNorm());
        const Vec<Dim> e = s * (a - b);
        const SmallVec<Dim, double> f = s * (sa - sb);
        SmallVec<Dim, double> g = sa;
        g -= f;
        const Vec<Dim> h = a - e;
        for (int d = 0; d < Dim; ++d) {
            ASSERT_EQ(f[d], e[d]);
            ASSERT_EQ(g[d], h[d]);
        }
    }
}

TEST(PairArithmetic, SmallVecGivesEigensBits2D) { expect_smallvec_is_eigen<2>(5); }
TEST(PairArithmetic, SmallVecGivesEigensBits3D) { expect_smallvec_is_eigen<3>(6); }

// |float - double| of every rate, over the sample's typical size of that rate.
template <class PhysicsT, int Dim = PhysicsT::dim>
double worst_float_error(const PhysicsT& phys, int n) {
    const auto samples = random_pair_samples<Dim>(n, 17);
    std::vector<FluidRates<Dim, double>> exact;
    std::vector<FluidRates<Dim, float>> single;
    double scale_v = 0, scale_rho = 0, scale_x = 0;
    for (const auto& s : samples) {
        exact.push_back(pair_rates<double>(phys, s));
        single.push_back(pair_rates<float>(phys, s));
        scale_v = std::max(scale_v, exact.back().dv_dt.norm());
        scale_rho = std::max(scale_rho, std::abs(exact.back().drho_dt));
        scale_x = std::max(scale_x, exact.back().xsph_dv.norm());
    }
    double worst = 0;
    for (std::size_t k = 0; k < samples.size(); ++k) {
        for (int d = 0; d < Dim; ++d) {
            worst = std::max(worst, std::abs(single[k].dv_dt[d] - exact[k].dv_dt[d]) / scale_v);
            worst = std::max(worst, std::abs(single[k].xsph_dv[d] - exact[k].xsph_dv[d]) / scale_x);
        }
        worst = std::max(worst, std::abs(single[k].drho_dt - exact[k].drho_dt) / scale_rho);
    }
    return worst;
}

TEST(PairArithmetic, FloatAgreesWithDoubleToFloatPrecision) {
    constexpr int n = 100000;
    // float's unit round-off is 6e-8; a pair's rates pass through about twenty operations.
    EXPECT_LT(worst_float_error(baseline_physics<2>(), n), 1e-5);
    EXPECT_LT(worst_float_error(baseline_physics<3>(), n), 1e-5);
    EXPECT_LT(worst_float_error(modern_physics<2>(), n), 1e-5);
    EXPECT_LT(worst_float_error(modern_physics<3>(), n), 1e-5);
}

TEST(PairArithmetic, TheComparisonSeesAWrongTerm) {
    // The same comparison with one term changed in the float evaluation must fail: a float pair with
    // the ghosts' flag flipped gives other XSPH and density-diffusion rates.
    const auto phys = modern_physics<2>();
    auto samples = random_pair_samples<2>(2000, 23);
    double worst = 0, scale = 0;
    for (auto& s : samples) {
        const auto exact = pair_rates<double>(phys, s);
        s.j_is_boundary = !s.j_is_boundary;
        const auto flipped = pair_rates<float>(phys, s);
        scale = std::max(scale, exact.xsph_dv.norm());
        for (int d = 0; d < 2; ++d) worst = std::max(worst, double(std::abs(flipped.xsph_dv[d] - exact.xsph_dv[d])));
    }
    EXPECT_GT(worst / scale, 1e-2);
}

}  // namespace
}  // namespace surge
