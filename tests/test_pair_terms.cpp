// SPDX-License-Identifier: BSD-3-Clause
// Pair terms: what j adds to i and what i adds to j conserve linear momentum to round-off
// (m_i a_ij + m_j a_ji = 0), continuity is symmetric, and Physics::pair is the sum of its terms.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "integrate/time_step.hpp"
#include "interactions/artificial_viscosity.hpp"
#include "interactions/density_diffusion.hpp"
#include "interactions/laminar_viscosity.hpp"
#include "interactions/xsph.hpp"
#include "kernels/cubic_spline.hpp"
#include "solver/physics.hpp"

namespace surge {
namespace {

struct TwoParticles {
    Vec<2> x_i, x_j, v_i, v_j;
    double m_i, m_j, rho_i, rho_j, p_i, p_j;
};

// The pair as seen from i (neighbour j) or, with `swap`, from j (neighbour i).
Pair<2> pair_of(const TwoParticles& s, const CubicSpline<2>& k, bool swap) {
    Pair<2> q;
    q.r_ij = swap ? Vec<2>(s.x_j - s.x_i) : Vec<2>(s.x_i - s.x_j);
    q.v_ij = swap ? Vec<2>(s.v_j - s.v_i) : Vec<2>(s.v_i - s.v_j);
    q.r2 = q.r_ij.squaredNorm();
    const double r = std::sqrt(q.r2);
    q.grad_W = k.dW_dr(r) / r * q.r_ij;
    q.W = k.W(r);
    q.m_j = swap ? s.m_i : s.m_j;
    q.rho_i = swap ? s.rho_j : s.rho_i;
    q.rho_j = swap ? s.rho_i : s.rho_j;
    q.p_i = swap ? s.p_j : s.p_i;
    q.p_j = swap ? s.p_i : s.p_j;
    q.p_rho2_i = q.p_i / (q.rho_i * q.rho_i);
    q.p_rho2_j = q.p_j / (q.rho_j * q.rho_j);
    q.j_is_boundary = false;
    return q;
}

std::vector<TwoParticles> random_pairs(int n) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<TwoParticles> out;
    for (int k = 0; k < n; ++k) {
        TwoParticles s;
        s.x_i = Vec<2>(0, 0);
        s.x_j = Vec<2>(0.012 * u(rng), 0.012 * u(rng));
        s.v_i = Vec<2>(u(rng), u(rng));
        s.v_j = Vec<2>(u(rng), u(rng));
        s.m_i = 0.04 * (1.2 + u(rng) * 0.1);
        s.m_j = 0.04 * (1.2 + u(rng) * 0.1);
        s.rho_i = 1000 * (1 + 0.02 * u(rng));
        s.rho_j = 1000 * (1 + 0.02 * u(rng));
        s.p_i = 2000 * u(rng);
        s.p_j = 2000 * u(rng);
        out.push_back(s);
    }
    return out;
}

template <class Term>
void expect_momentum_conserved(const Term& term) {
    const CubicSpline<2> k(0.0065);
    int checked = 0, active = 0;
    for (const TwoParticles& s : random_pairs(200)) {
        if ((s.x_i - s.x_j).norm() >= k.support_radius() || (s.x_i - s.x_j).norm() == 0) continue;
        FluidRates<2> on_i, on_j;
        term.pair(on_i, pair_of(s, k, false));
        term.pair(on_j, pair_of(s, k, true));
        const Vec<2> total = s.m_i * on_i.dv_dt + s.m_j * on_j.dv_dt;
        const double scale = s.m_i * on_i.dv_dt.norm() + 1e-300;
        EXPECT_LT(total.norm(), 1e-12 * scale);
        if (on_i.dv_dt.norm() > 0) ++active;  // artificial viscosity acts on approaching pairs only
        ++checked;
    }
    EXPECT_GT(checked, 50);
    EXPECT_GT(active, checked / 4) << "the term did nothing on most pairs";
}

TEST(PairTerms, PressureGradientConservesMomentum) { expect_momentum_conserved(SymmetricPressureGradient{}); }
TEST(PairTerms, LoShaoViscosityConservesMomentum) {
    expect_momentum_conserved(LaminarViscosityLoShao2002{1e-6, 0.01 * 0.0065 * 0.0065});
}
TEST(PairTerms, ArtificialViscosityConservesMomentum) {
    expect_momentum_conserved(ArtificialViscosityMonaghan1992{0.1, 0.2, 24.0, 0.0065, 0.01 * 0.0065 * 0.0065});
}

TEST(PairTerms, XsphCorrectionConservesMomentum) {
    const CubicSpline<2> k(0.0065);
    const XsphMonaghan1989 xsph{0.5, false};
    for (const TwoParticles& s : random_pairs(50)) {
        FluidRates<2> on_i, on_j;
        xsph.pair(on_i, pair_of(s, k, false));
        xsph.pair(on_j, pair_of(s, k, true));
        EXPECT_LT((s.m_i * on_i.xsph_dv + s.m_j * on_j.xsph_dv).norm(), 1e-15);
    }
}

TEST(PairTerms, ContinuityIsSymmetric) {
    const CubicSpline<2> k(0.0065);
    for (const TwoParticles& s : random_pairs(50)) {
        FluidRates<2> on_i, on_j;
        ContinuityDensity{}.pair(on_i, pair_of(s, k, false));
        ContinuityDensity{}.pair(on_j, pair_of(s, k, true));
        // drho_i / m_j = drho_j / m_i = v_ij . grad W_ij
        EXPECT_NEAR(on_i.drho_dt / s.m_j, on_j.drho_dt / s.m_i, 1e-9 * (std::abs(on_i.drho_dt / s.m_j) + 1e-30));
    }
}

TEST(PairTerms, DensityDiffusionConservesMassAndDiffuses) {
    const CubicSpline<2> k(0.0065);
    const DensityDiffusionMolteni2009 dd{0.1, 0.0065, 24.0, 0.01 * 0.0065 * 0.0065};
    for (const TwoParticles& s : random_pairs(50)) {
        FluidRates<2> on_i, on_j;
        dd.pair(on_i, pair_of(s, k, false));
        dd.pair(on_j, pair_of(s, k, true));
        // Mass conservation of the diffusive flux: m_i/rho_i drho_i + m_j/rho_j drho_j = 0 (volumes V = m/rho).
        const double Vi = s.m_i / s.rho_i, Vj = s.m_j / s.rho_j;
        EXPECT_NEAR(Vi * on_i.drho_dt + Vj * on_j.drho_dt, 0.0, 1e-12 * (std::abs(Vi * on_i.drho_dt) + 1e-30));
        // Diffusive: the denser particle loses density.
        if (s.rho_j > s.rho_i) {
            EXPECT_GE(on_i.drho_dt, 0.0);
        }
    }
}

TEST(PairTerms, PhysicsPairIsTheSumOfItsTerms) {
    const CubicSpline<2> k(0.0065);
    const LaminarViscosityLoShao2002 visc{1e-6, 0.01 * 0.0065 * 0.0065};
    const XsphMonaghan1989 xsph{0.5, false};
    const Tait eos(TaitParams{1000, 24, 7, 0.95, true});
    const DensityDiffusionMolteni2009 dd{0.1, 0.0065, 24.0, 0.01 * 0.0065 * 0.0065};
    using P = Physics<2, CubicSpline<2>, LaminarViscosityLoShao2002, Off, XsphMonaghan1989, DensityDiffusionMolteni2009>;
    const P phys{k, visc, Off{}, xsph, dd, eos, LennardJonesWall{1, 1}, Vec<2>::Zero()};
    for (const TwoParticles& s : random_pairs(20)) {
        const Pair<2> q = pair_of(s, k, false);
        FluidRates<2> whole, parts;
        phys.pair(whole, q);
        ContinuityDensity{}.pair(parts, q);
        SymmetricPressureGradient{}.pair(parts, q);
        visc.pair(parts, q);
        xsph.pair(parts, q);
        dd.pair(parts, q);
        EXPECT_EQ(whole.dv_dt, parts.dv_dt);
        EXPECT_EQ(whole.drho_dt, parts.drho_dt);
        EXPECT_EQ(whole.xsph_dv, parts.xsph_dv);
    }
}

TEST(PairTerms, LennardJonesRepelsInsideCutoffOnly) {
    const LennardJonesWall lj{14.7, 0.004};
    const Vec<2> near(0.0, 0.003), at(0.0, 0.004), far(0.0, 0.006);
    EXPECT_GT(lj.acceleration(near, near.squaredNorm())[1], 0.0);
    EXPECT_NEAR(lj.acceleration(at, at.squaredNorm())[1], 0.0, 1e-9);
    EXPECT_EQ(lj.acceleration(far, far.squaredNorm())[1], 0.0);
}

// The stiffness the time step bounds is -d a_r / dr of the force itself (central differences), and it
// grows steeply inside the cut-off: at 0.58 r0 (where a particle was thrown out) some 700x its value at r0.
TEST(PairTerms, LennardJonesStiffnessIsTheForceDerivative) {
    const LennardJonesWall lj{14.7, 0.004};
    auto a_r = [&](double r) { const Vec<2> x(0.0, r); return lj.acceleration(x, r * r)[1]; };
    for (double r : {0.0020, 0.0025, 0.0030, 0.0035, 0.0039}) {
        const double d = 1e-9;
        const double k = -(a_r(r + d) - a_r(r - d)) / (2 * d);
        EXPECT_NEAR(lj.stiffness(r * r), k, 1e-5 * k) << "r = " << r;
    }
    EXPECT_EQ(lj.stiffness(0.004 * 0.004 * 1.01), 0.0);
    EXPECT_GT(lj.stiffness(std::pow(0.58 * 0.004, 2)) / lj.stiffness(std::pow(0.9999 * 0.004, 2)), 500.0);
}

TEST(TimeStep, TheStiffestWallContactBoundsTheStep) {
    const TimeStepLimits l{0.2, 0.25, 0.125, 0.013, 40.0, 1e-6};
    const TimeStepBounds free = time_step_bounds(l, StateExtremes{1.0, 10.0, 0.0});
    EXPECT_EQ(free.dt(), free.cfl);
    const double k = 1e10;  // [1/s^2]
    const TimeStepBounds wall = time_step_bounds(l, StateExtremes{1.0, 10.0, k});
    EXPECT_DOUBLE_EQ(wall.wall, 0.25 / std::sqrt(k));
    EXPECT_EQ(wall.dt(), wall.wall);
}

}  // namespace
}  // namespace surge
