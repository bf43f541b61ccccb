// SPDX-License-Identifier: BSD-3-Clause
// Random neighbour pairs within the kernel support, and what the full pair sum gives for one of them
// in arithmetic T. The host test (test_pair_arithmetic.cpp) and the CUDA test (cuda/test_device_pairs.cu)
// evaluate the same function, so host and device are compared on exactly the same code.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "core/device.hpp"
#include "interactions/artificial_viscosity.hpp"
#include "interactions/density_diffusion_fourtakas.hpp"
#include "interactions/laminar_viscosity.hpp"
#include "interactions/xsph.hpp"
#include "kernels/cubic_spline.hpp"
#include "kernels/wendland_c2.hpp"
#include "solver/fluid_rates.hpp"
#include "solver/physics.hpp"

namespace surge {

template <int Dim>
struct PairSample {
    ParticleRef<Dim> i;
    Vec<Dim> x_j, v_j;
    Real m_j, rho_j, p_j;
    bool j_is_boundary;
};

// The baseline of the founding paper, and the modern preset's terms (artificial viscosity, Fourtakas
// density diffusion, XSPH over fluid only) with the Wendland kernel, so that both kernels are sampled;
// for h = 1.3 dx at dx = 4 mm. (device/device_physics.hpp's ModernPhysics is the preset itself, with the
// cubic spline: these names are the samples' own.)
constexpr Real sample_dx = 0.004;
constexpr Real sample_h = 1.3 * sample_dx;

template <int Dim>
using SampleBaselinePhysics = Physics<Dim, CubicSpline<Dim>, LaminarViscosityLoShao2002, Off, XsphMonaghan1989, Off>;
template <int Dim>
using SampleWendlandPhysics = Physics<Dim, WendlandC2<Dim>, LaminarViscosityLoShao2002, ArtificialViscosityMonaghan1992,
                              XsphMonaghan1989, DensityDiffusionFourtakas2019>;

template <int Dim>
SampleBaselinePhysics<Dim> baseline_physics() {
    const Real eta2 = 0.01 * sample_h * sample_h, c0 = 24.0;
    Vec<Dim> g = Vec<Dim>::Zero();
    g[Dim - 1] = -9.81;
    return {CubicSpline<Dim>(sample_h), LaminarViscosityLoShao2002{1e-6, eta2}, Off{}, XsphMonaghan1989{0.5, false},
            Off{}, Tait(TaitParams{1000.0, c0, 7.0, 0.95, true}), LennardJonesWall{0.0, 0.0}, g};
}

template <int Dim>
SampleWendlandPhysics<Dim> modern_physics() {
    const Real eta2 = 0.01 * sample_h * sample_h, c0 = 24.0;
    Vec<Dim> g = Vec<Dim>::Zero();
    g[Dim - 1] = -9.81;
    const HydrostaticOffset rho_H{9.81 / (c0 * c0 * 1000.0), 1.0 / 82000.0};
    return {WendlandC2<Dim>(sample_h),
            LaminarViscosityLoShao2002{1e-6, eta2},
            ArtificialViscosityMonaghan1992{0.01, 0.0, c0, sample_h, eta2},
            XsphMonaghan1989{0.5, true},
            DensityDiffusionFourtakas2019{0.1, sample_h, c0, eta2, rho_H},
            Tait(TaitParams{1000.0, c0, 7.0, 0.95, true}),
            LennardJonesWall{0.0, 0.0},
            g};
}

// n pairs with |r_ij| in (0, 2h), water-like densities and pressures, speeds up to 2 m/s; one in
// eight j is a ghost.
template <int Dim>
std::vector<PairSample<Dim>> random_pair_samples(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<Real> u(-1, 1), unit(0, 1);
    std::vector<PairSample<Dim>> out;
    while (static_cast<int>(out.size()) < n) {
        PairSample<Dim> s;
        for (int a = 0; a < Dim; ++a) {
            s.i.x[a] = 0.3 * unit(rng);
            s.x_j[a] = s.i.x[a] + 2.0 * sample_h * u(rng);
            s.i.v[a] = 2.0 * u(rng);
            s.v_j[a] = 2.0 * u(rng);
        }
        const Real r2 = (s.i.x - s.x_j).squaredNorm();
        if (!(r2 > 0.0 && r2 < 4.0 * sample_h * sample_h)) continue;
        s.i.rho = 1000.0 * (1.0 + 0.02 * u(rng));
        s.rho_j = 1000.0 * (1.0 + 0.02 * u(rng));
        s.i.p = 3000.0 * u(rng);
        s.p_j = 3000.0 * u(rng);
        s.i.p_rho2 = s.i.p / (s.i.rho * s.i.rho);
        s.m_j = 1000.0 * std::pow(sample_dx, Dim) * (1.0 + 0.05 * u(rng));
        s.j_is_boundary = unit(rng) < 0.125;
        out.push_back(s);
    }
    return out;
}

// Everything j adds to i, evaluated in arithmetic T (positions subtracted in Real, as the engine does).
template <class T, class PhysicsT, int Dim = PhysicsT::dim>
SURGE_HD FluidRates<Dim, T> pair_rates(const PhysicsT& phys, const PairSample<Dim>& s) {
    SourceOf<Dim, T> j;
    j.v = in_arithmetic<T>(s.v_j);
    j.m = T(s.m_j);
    j.rho = T(s.rho_j);
    j.p = T(s.p_j);
    j.p_rho2 = T(s.p_j / (s.rho_j * s.rho_j));
    j.is_boundary = s.j_is_boundary;
    const Vec<Dim> r = s.i.x - s.x_j;
    const VecOf<Dim, T> r_ij = in_arithmetic<T>(r);
    FluidRates<Dim, T> acc;
    phys.pair(acc, make_pair(phys, s.i, j, r_ij, T(r.squaredNorm())));
    return acc;
}

}  // namespace surge
