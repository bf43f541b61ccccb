// SPDX-License-Identifier: BSD-3-Clause
// Rates of one fluid particle i: its kernel sums over fluid and ghost neighbours, the Type I wall
// force and gravity. This is the loop body of every force pass.
#pragma once

#include <algorithm>
#include <cmath>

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

template <class PhysicsT, int Dim = PhysicsT::dim>
SURGE_HD Pair<Dim> make_pair(const PhysicsT& phys, const ParticleRef<Dim>& i, const SourceBlock<Dim>& s,
                             Index j, const Vec<Dim>& r_ij, Real r2) {
    Pair<Dim> q;
    const Real r = std::sqrt(r2);
    q.r_ij = r_ij;
    q.r2 = r2;
    q.v_ij = i.v - s.v[j];
    // The self pair (r = 0) has a zero gradient; dividing by r there would give NaN.
    q.grad_W = r > 0.0 ? Vec<Dim>((phys.kernel.dW_dr(r) / r) * r_ij) : Vec<Dim>::Zero();
    q.W = PhysicsT::needs_W ? phys.kernel.W(r) : 0.0;
    q.m_j = s.m[j];
    q.rho_i = i.rho;
    q.rho_j = s.rho[j];
    q.p_i = i.p;
    q.p_j = s.p[j];
    q.p_rho2_i = i.p_rho2;
    q.p_rho2_j = s.p_rho2[j];
    q.j_is_boundary = s.body[j] >= 0;
    return q;
}

// What a rate pass computes: everything, or only d rho/dt and the XSPH drift (RatesOf::density).
enum class RatesOf { all, density };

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
    if constexpr (What == RatesOf::density) return acc;
    nb.wall_cells.for_each_candidate(i.x, [&](Index j) {
        const Vec<Dim> r_ij = i.x - nb.walls.x[j];
        const Real r2 = r_ij.squaredNorm();
        acc.dv_dt += phys.wall_force.acceleration(r_ij, r2);
        acc.wall_stiffness = std::max(acc.wall_stiffness, phys.wall_force.stiffness(r2));
    });
    acc.dv_dt += phys.gravity;
    return acc;
}

}  // namespace surge
