// SPDX-License-Identifier: BSD-3-Clause
// Rates of one fluid particle i: its kernel sums over fluid and ghost neighbours, the Type I wall
// force and gravity. This is the loop body of every force pass.
#pragma once

#include <algorithm>
#include <cmath>

#include "interactions/pair.hpp"
#include "solver/neighbourhood.hpp"

namespace surge {

template <int Dim>
struct ParticleRef {
    Vec<Dim> x, v;
    Real rho, p;
    Real p_rho2;  // p / rho^2
};

// Particle i of f as its neighbour loop sees it; the solver and the body-force measurement share it,
// so a measured force is made of exactly the interactions the solver applied.
template <int Dim>
SURGE_HD ParticleRef<Dim> particle_ref(const FluidParticles<Dim>& f, Index i) {
    return {f.x[i], f.v[i], f.rho[i], f.p[i], f.p[i] / (f.rho[i] * f.rho[i])};
}

// What a pair reads of its neighbour j, in arithmetic T.
template <int Dim, class T = Real>
struct SourceOf {
    VecOf<Dim, T> v;
    T m, rho, p, p_rho2;
    bool is_boundary;
};

template <int Dim>
SURGE_HD SourceOf<Dim> source_of(const SourceBlock<Dim>& s, Index j) {
    return {s.v[j], s.m[j], s.rho[j], s.p[j], s.p_rho2[j], s.body[j] >= 0};
}

// The pair (i, j) in arithmetic T, from r_ij and r2 = |r_ij|^2 < support^2.
template <class PhysicsT, class T, int Dim = PhysicsT::dim>
SURGE_HD Pair<Dim, T> make_pair(const PhysicsT& phys, const ParticleRef<Dim>& i, const SourceOf<Dim, T>& j,
                                const VecOf<Dim, T>& r_ij, T r2) {
    using std::sqrt;
    Pair<Dim, T> q;
    const T r = sqrt(r2);
    q.r_ij = r_ij;
    q.r2 = r2;
    q.v_ij = in_arithmetic<T>(i.v) - j.v;
    // The self pair (r = 0) has a zero gradient; dividing by r there would give NaN.
    q.grad_W = select(r > 0.0, T(phys.kernel.dW_dr(r) / r), T(0.0)) * r_ij;
    q.W = PhysicsT::needs_W ? phys.kernel.W(r) : T(0.0);
    q.m_j = j.m;
    q.rho_i = T(i.rho);
    q.rho_j = j.rho;
    q.p_i = T(i.p);
    q.p_j = j.p;
    q.p_rho2_i = T(i.p_rho2);
    q.p_rho2_j = j.p_rho2;
    q.j_is_boundary = j.is_boundary;
    return q;
}

template <class PhysicsT, int Dim = PhysicsT::dim>
SURGE_HD Pair<Dim> make_pair(const PhysicsT& phys, const ParticleRef<Dim>& i, const SourceBlock<Dim>& s,
                             Index j, const Vec<Dim>& r_ij, Real r2) {
    return make_pair(phys, i, source_of(s, j), r_ij, r2);
}

// What a rate pass computes: everything, or only d rho/dt and the XSPH drift (RatesOf::density).
enum class RatesOf { all, density };

// The Type I wall force and gravity, which every full rate pass adds after the kernel sums.
template <class PhysicsT, int Dim = PhysicsT::dim>
void add_walls_and_gravity(const PhysicsT& phys, const ParticleRef<Dim>& i, const Neighbourhood<Dim>& nb,
                           FluidRates<Dim>& acc) {
    nb.wall_cells.for_each_candidate(i.x, [&](Index j) {
        const Vec<Dim> r_ij = i.x - nb.walls.x[j];
        const Real r2 = r_ij.squaredNorm();
        acc.dv_dt += phys.wall_force.acceleration(r_ij, r2);
        acc.wall_stiffness = std::max(acc.wall_stiffness, phys.wall_force.stiffness(r2));
    });
    acc.dv_dt += phys.gravity;
}

template <class PhysicsT, RatesOf What = RatesOf::all, int Dim = PhysicsT::dim>
FluidRates<Dim> fluid_rates(const PhysicsT& phys, const ParticleRef<Dim>& i, const Neighbourhood<Dim>& nb) {
    FluidRates<Dim> acc;
    const Real support2 = phys.kernel.support_radius() * phys.kernel.support_radius();
    nb.source_cells.for_each_candidate(i.x, [&](Index j) {
        const Vec<Dim> r_ij = i.x - nb.sources.x[j];
        const Real r2 = r_ij.squaredNorm();
        if (r2 >= support2) return;
        if constexpr (What == RatesOf::all) phys.pair(acc, make_pair(phys, i, nb.sources, j, r_ij, r2));
        else phys.density_pair(acc, make_pair(phys, i, nb.sources, j, r_ij, r2));
    });
    if constexpr (What == RatesOf::all) add_walls_and_gravity(phys, i, nb, acc);
    return acc;
}

}  // namespace surge
