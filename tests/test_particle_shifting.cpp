// SPDX-License-Identifier: BSD-3-Clause
// Particle shifting (solver/particle_shifting.hpp): the cell search's sums are the brute-force sums; an
// even lattice, the free surface and still water are not shifted; a paired particle is pushed apart,
// by no more than the bound.
#include <gtest/gtest.h>

#include <vector>

#include "kernels/cubic_spline.hpp"
#include "neighbours/cell_list.hpp"
#include "solver/concentration_sums.hpp"

namespace surge {
namespace {

constexpr double dx = 1e-3, h = 1.3 * dx, rho0 = 1000.0, m = rho0 * dx * dx;

// Particles as the single source block of a cell search (fluid only: the sums read x, m and rho).
struct Block {
    FluidParticles<2> f;
    CellList<2> cells;
    std::vector<Real> p_rho2;
    std::vector<Index> body;

    explicit Block(FluidParticles<2> particles) : f(std::move(particles)) {
        const auto grid = CellGrid<2>::covering(Vec<2>::Constant(-0.02), Vec<2>::Constant(0.02), 2 * h);
        cells.build(grid, f.x);
        f.permute(cells.order());
        cells.adopt_sorted();
        p_rho2.assign(f.size(), 0.0);
        body.assign(f.size(), -1);
    }
    FaceSources<2> sources() const {
        return {{SourceView<2>{f.x.data(), f.v.data(), f.rho.data(), f.p.data(), f.m.data(), p_rho2.data(), body.data()}},
                {cells.ranges()},
                1};
    }
    // The slot of the particle first pushed back as id `id`.
    Index slot(std::int64_t id) const {
        for (Index i = 0; i < f.size(); ++i)
            if (f.id[i] == id) return i;
        return -1;
    }
};

// Rows b = -5 .. top of an 11-wide lattice; the centre (0, 0) pushed first, moved by `offset`.
FluidParticles<2> lattice(int top = 5, Vec<2> offset = Vec<2>::Zero()) {
    FluidParticles<2> f;
    f.push_back(offset, rho0, m);
    for (int a = -5; a <= 5; ++a)
        for (int b = -5; b <= top; ++b)
            if (a != 0 || b != 0) f.push_back(Vec<2>(a * dx, b * dx), rho0, m);
    return f;
}

// The N^2 oracle: every particle of f within 2h of x_i.
ConcentrationGradient<2> brute_sums(const CubicSpline<2>& kernel, const FluidParticles<2>& f, const Vec<2>& x_i) {
    ConcentrationGradient<2> s;
    for (Index j = 0; j < f.size(); ++j) {
        const Vec<2> r_ij = x_i - f.x[j];
        if (r_ij.squaredNorm() < 4 * h * h) s.add(kernel, r_ij, r_ij.squaredNorm(), f.m[j] / f.rho[j]);
    }
    return s;
}

const ParticleShiftingLind2012 lind{2.0, 1.5, 0.1 * dx};
constexpr double speed = 1.0, dt = 1e-4;  // [m/s], [s]: a shift of some 0.1 dx on a paired particle

TEST(ParticleShifting, TheCellSearchSumsWhatBruteForceSums) {
    const CubicSpline<2> kernel(h);
    const Block b(lattice(5, Vec<2>(0.3 * dx, 0.1 * dx)));
    for (Index i = 0; i < b.f.size(); ++i) {
        const auto cell = concentration_at(kernel, b.f.x[i], b.sources());
        const auto brute = brute_sums(kernel, b.f, b.f.x[i]);
        EXPECT_NEAR((cell.grad_C - brute.grad_C).norm(), 0.0, 1e-9 * (1.0 / h)) << i;
        EXPECT_NEAR(cell.div_r, brute.div_r, 1e-12) << i;
    }
}

TEST(ParticleShifting, AnEvenLatticeIsNotShiftedAndReadsTheDimensionCountInTheBulk) {
    const CubicSpline<2> kernel(h);
    const Block b(lattice());
    const auto s = concentration_at(kernel, b.f.x[b.slot(0)], b.sources());
    EXPECT_LT(s.grad_C.norm() * h, 1e-12);
    // 2.02 at h = 1.3 dx, the lattice sum's discretisation error; well above the threshold: a whole shift
    EXPECT_NEAR(s.div_r, 2.0, 0.05);
    EXPECT_LT(lind.shift(s, speed, h, dt).norm(), 1e-15 * dx);
}

TEST(ParticleShifting, APairedParticleIsPushedBackFromItsNeighbour) {
    const CubicSpline<2> kernel(h);
    const Block b(lattice(5, Vec<2>(0.3 * dx, 0.0)));  // 0.7 dx from its right neighbour
    const auto s = concentration_at(kernel, b.f.x[b.slot(0)], b.sources());
    const Vec<2> dr = lind.shift(s, speed, h, dt);
    EXPECT_LT(dr[0], -0.01 * dx) << dr.transpose();  // away from the neighbour it came near
    EXPECT_LT(std::abs(dr[1]), 1e-12 * dx) << dr.transpose();
    EXPECT_LE(dr.norm(), lind.max_shift * (1 + 1e-12));
    EXPECT_EQ(lind.shift(s, 0.0, h, dt).norm(), 0.0) << "still water was shifted";
}

TEST(ParticleShifting, TheShiftIsBoundedAndKeepsItsDirection) {
    const CubicSpline<2> kernel(h);
    const Block b(lattice(5, Vec<2>(0.3 * dx, 0.2 * dx)));
    const auto s = concentration_at(kernel, b.f.x[b.slot(0)], b.sources());
    const Vec<2> free = lind.shift(s, speed, h, dt);
    ASSERT_LT(free.norm(), lind.max_shift);
    const Vec<2> bound = lind.shift(s, 1e3 * speed, h, dt);
    EXPECT_NEAR(bound.norm(), lind.max_shift, 1e-12 * lind.max_shift);
    EXPECT_NEAR(bound.normalized().dot(free.normalized()), 1.0, 1e-12);
}

TEST(ParticleShifting, TheFreeSurfaceIsNotShiftedAndTheBulkBelowItIs) {
    const CubicSpline<2> kernel(h);
    const Block b(lattice(0));  // the top row at b = 0, the centre on it
    const auto top = concentration_at(kernel, b.f.x[b.slot(0)], b.sources());
    EXPECT_LT(top.div_r, lind.threshold);
    EXPECT_GT(top.grad_C.norm() * h, 0.1) << "the cut-off support should leave a gradient into the water";
    EXPECT_EQ(lind.shift(top, speed, h, dt).norm(), 0.0) << "a surface particle was shifted out of the water";
    // Three rows down the support is whole: the ramp is 1, and the sums are the bulk's.
    const Vec<2> deep(0.0, -3 * dx);
    const auto bulk = brute_sums(kernel, b.f, deep);
    EXPECT_NEAR(bulk.div_r, 2.0, 0.05);
}

}  // namespace
}  // namespace surge
