// SPDX-License-Identifier: BSD-3-Clause
// Kernel properties: partition of unity and vanishing gradient sum inside a regular lattice (2D, 3D),
// derivative against finite differences, compact support.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cmath>
#include <limits>
#include <random>

#include "kernels/cubic_spline.hpp"
#include "kernels/wendland_c2.hpp"

namespace surge {
namespace {

template <class K>
struct KernelTest : ::testing::Test {};
using Kernels = ::testing::Types<CubicSpline<2>, CubicSpline<3>, WendlandC2<2>, WendlandC2<3>>;
TYPED_TEST_SUITE(KernelTest, Kernels);

template <int Dim>
constexpr int dim_of(const CubicSpline<Dim>*) { return Dim; }
template <int Dim>
constexpr int dim_of(const WendlandC2<Dim>*) { return Dim; }

struct LatticeSums {
    double W;          // sum_j V_j W_ij, ~1
    double grad_ratio; // |sum_j V_j grad W_ij| / sum_j V_j |grad W_ij|, ~0 (dimensionless)
};

// Sums over a lattice of spacing dx around x_i (a lattice node when offset = 0).
template <class K, int Dim>
LatticeSums lattice_sums(const K& k, double dx, const Vec<Dim>& x_i) {
    const int n = static_cast<int>(std::ceil(k.support_radius() / dx)) + 1;
    const double V = std::pow(dx, Dim);
    const int side = 2 * n + 1;
    const int total = static_cast<int>(std::pow(side, Dim));
    double sum_W = 0, sum_abs = 0;
    Vec<Dim> sum_grad = Vec<Dim>::Zero();
    for (int flat = 0; flat < total; ++flat) {
        Vec<Dim> x_j;
        int rest = flat;
        for (int a = 0; a < Dim; ++a) {
            x_j[a] = (rest % side - n) * dx;
            rest /= side;
        }
        const Vec<Dim> r_ij = x_i - x_j;
        const double r = r_ij.norm();
        sum_W += V * k.W(r);
        if (r > 0) {
            sum_grad += V * k.dW_dr(r) / r * r_ij;
            sum_abs += V * std::abs(k.dW_dr(r));
        }
    }
    return {sum_W, sum_grad.norm() / sum_abs};
}

// At a node the sums are exact by symmetry; off a node they carry the discretisation error of the
// lattice, which must shrink as h/dx grows (measured: <= 1.1% and 1.9% at h/dx = 1.3, <= 0.12% and
// 0.33% at h/dx = 2).
TYPED_TEST(KernelTest, PartitionOfUnityAndZeroGradientSum) {
    constexpr int Dim = dim_of(static_cast<TypeParam*>(nullptr));
    const double dx = 0.01;
    struct Case {
        double ratio, unity_tol, grad_tol;
    };
    for (const Case c : {Case{1.3, 0.015, 0.025}, Case{1.5, 0.015, 0.025}, Case{2.0, 0.002, 0.005}}) {
        const TypeParam k(c.ratio * dx);
        const LatticeSums at_node = lattice_sums<TypeParam, Dim>(k, dx, Vec<Dim>::Zero());
        EXPECT_NEAR(at_node.W, 1.0, c.unity_tol) << "h/dx = " << c.ratio;
        EXPECT_LT(at_node.grad_ratio, 1e-12) << "h/dx = " << c.ratio;
        Vec<Dim> off = Vec<Dim>::Constant(0.3 * dx);
        off[0] = 0.21 * dx;
        const LatticeSums off_node = lattice_sums<TypeParam, Dim>(k, dx, off);
        EXPECT_NEAR(off_node.W, 1.0, c.unity_tol) << "h/dx = " << c.ratio;
        EXPECT_LT(off_node.grad_ratio, c.grad_tol) << "h/dx = " << c.ratio;
        EXPECT_GT(off_node.grad_ratio, 0.0);
    }
}

TYPED_TEST(KernelTest, DerivativeMatchesFiniteDifference) {
    const TypeParam k(0.013);
    for (double q = 0.05; q < 2.0; q += 0.1) {
        const double r = q * k.h, e = 1e-7;
        const double fd = (k.W(r + e) - k.W(r - e)) / (2 * e);
        EXPECT_NEAR(k.dW_dr(r), fd, 1e-5 * std::abs(k.W(0.0)) / k.h) << "q = " << q;
    }
}

TYPED_TEST(KernelTest, CompactSupport) {
    const TypeParam k(0.01);
    EXPECT_EQ(k.W(2.0 * k.h + 1e-12), 0.0);
    EXPECT_EQ(k.dW_dr(2.0 * k.h + 1e-12), 0.0);
    EXPECT_GT(k.W(1.99 * k.h), 0.0);
}

// The branch-free evaluation (every piece computed, one selected; solver/pair_run.hpp) is the branching
// one to the bit: at random q in [0, 2.2), at the pieces' joins and at their neighbouring doubles, at 0,
// and for NaN. In float as well, the device's arithmetic.
std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }
std::uint32_t bits(float x) { return std::bit_cast<std::uint32_t>(x); }

template <class K, class T>
void expect_branch_free_is_branching(const K& k, T r) {
    const T W = k.W(r), W_free = k.W(r, BranchFree{});
    const T dW = k.dW_dr(r), dW_free = k.dW_dr(r, BranchFree{});
    if (std::isnan(W)) {
        EXPECT_TRUE(std::isnan(W_free) && std::isnan(dW) && std::isnan(dW_free)) << "r = " << r;
        return;
    }
    EXPECT_EQ(bits(W), bits(W_free)) << "W at r = " << r;
    EXPECT_EQ(bits(dW), bits(dW_free)) << "dW/dr at r = " << r;
}

TYPED_TEST(KernelTest, BranchFreeIsTheBranchingKernelToTheBit) {
    const TypeParam k(0.0013 * 1.3);
    std::mt19937_64 rng(12);
    std::uniform_real_distribution<double> q(0.0, 2.2);
    for (int n = 0; n < 200000; ++n) {
        const double r = q(rng) * k.h;
        expect_branch_free_is_branching(k, r);
        expect_branch_free_is_branching(k, static_cast<float>(r));
    }
    for (double join : {0.0, 1.0, 2.0}) {
        double r = join * k.h;
        for (int step = 0; step < 4; ++step) r = std::nextafter(r, -1.0);
        for (int step = 0; step < 9; ++step, r = std::nextafter(r, 1.0)) expect_branch_free_is_branching(k, r);
    }
    expect_branch_free_is_branching(k, std::numeric_limits<double>::quiet_NaN());
}

}  // namespace
}  // namespace surge
