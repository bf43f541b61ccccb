// SPDX-License-Identifier: BSD-3-Clause
// Rates of one fluid particle i: its kernel sums over fluid and ghost neighbours, the Type I wall
// force and gravity. This is the loop body of every force pass.
#pragma once

#include <cmath>
#include <type_traits>

#include "interactions/pair.hpp"
#include "solver/kernel_at.hpp"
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
SURGE_HD ParticleRef<Dim> particle_ref(const Vec<Dim>& x, const Vec<Dim>& v, Real rho, Real p) {
    return {x, v, rho, p, p / (rho * rho)};
}

template <int Dim>
SURGE_HD ParticleRef<Dim> particle_ref(const FluidParticles<Dim>& f, Index i) {
    return particle_ref(f.x[i], f.v[i], f.rho[i], f.p[i]);
}

// What a pair reads of its neighbour j, in arithmetic T.
template <int Dim, class T = Real>
struct SourceOf {
    VecOf<Dim, T> v;
    T m, rho, p, p_rho2;
    bool is_boundary;
};

template <class T = Real, int Dim>
SURGE_HD SourceOf<Dim, T> source_of(const SourceView<Dim>& s, Index j) {
    return {in_arithmetic<T>(s.v[j]), T(s.m[j]), T(s.rho[j]), T(s.p[j]), T(s.p_rho2[j]), s.body[j] >= 0};
}

// The pair (i, j) in arithmetic T, from r_ij, r2 = |r_ij|^2 < support^2 and the kernel there.
template <class PhysicsT, class T, int Dim = PhysicsT::dim>
SURGE_HD Pair<Dim, T> make_pair(const PhysicsT&, const ParticleRef<Dim>& i, const SourceOf<Dim, T>& j,
                                const VecOf<Dim, T>& r_ij, T r2, const KernelAt<T>& k) {
    Pair<Dim, T> q;
    q.r_ij = r_ij;
    q.r2 = r2;
    q.v_ij = in_arithmetic<T>(i.v) - j.v;
    q.grad_W = k.grad_over_r * r_ij;
    q.W = k.W;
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

template <class PhysicsT, class T, int Dim = PhysicsT::dim>
SURGE_HD Pair<Dim, T> make_pair(const PhysicsT& phys, const ParticleRef<Dim>& i, const SourceOf<Dim, T>& j,
                                const VecOf<Dim, T>& r_ij, T r2) {
    return make_pair(phys, i, j, r_ij, r2, kernel_at(phys, r2));
}

template <class PhysicsT, int Dim = PhysicsT::dim>
SURGE_HD Pair<Dim> make_pair(const PhysicsT& phys, const ParticleRef<Dim>& i, const SourceView<Dim>& s,
                             Index j, const Vec<Dim>& r_ij, Real r2) {
    return make_pair(phys, i, source_of(s, j), r_ij, r2);
}

// Rates summed in arithmetic T, handed on in Real (for T = Real, the rates themselves).
template <int Dim, class T>
SURGE_HD FluidRates<Dim> in_real(const FluidRates<Dim, T>& r) {
    if constexpr (std::is_same_v<T, Real>) {
        return r;
    } else {
        FluidRates<Dim> out;
        for (int a = 0; a < Dim; ++a) {
            out.dv_dt[a] = Real(r.dv_dt[a]);
            out.xsph_dv[a] = Real(r.xsph_dv[a]);
        }
        out.drho_dt = Real(r.drho_dt);
        out.wall_stiffness = Real(r.wall_stiffness);
        return out;
    }
}

// What a rate pass computes: everything, or only d rho/dt and the XSPH drift (RatesOf::density).
enum class RatesOf { all, density };

// One neighbour's terms added to acc: all of them, or those of d rho/dt and the XSPH drift.
template <RatesOf What, class PhysicsT, class T, int Dim = PhysicsT::dim>
SURGE_HD void add_pair(const PhysicsT& phys, FluidRates<Dim, T>& acc, const Pair<Dim, T>& q) {
    if constexpr (What == RatesOf::all) phys.pair(acc, q);
    else phys.density_pair(acc, q);
}

// The Type I wall force and gravity, which every full rate pass adds after the kernel sums.
// NB: a Neighbourhood or a ListedNeighbourhood (their wall_x and wall_cells); near_walls false: i is
// known to be out of the walls' reach, and only gravity is added.
// i_slot: i's index in a ListedNeighbourhood's rows, for its wall row (for_each_wall_candidate: the same
// wall particles within the force's reach, in the same order, as the cell search, which meets only exact
// zeros beyond it; so the same sum).
template <class PhysicsT, class T, class NB, int Dim = PhysicsT::dim>
SURGE_HD void add_walls_and_gravity(const PhysicsT& phys, const ParticleRef<Dim>& i, const NB& nb, FluidRates<Dim, T>& acc,
                                    bool near_walls = true, Index i_slot = 0) {
    if (near_walls) for_each_wall_candidate(nb, i_slot, i.x, [&](Index j) {
        const Vec<Dim> r_ij = i.x - nb.wall_x[j];
        const Real r2 = r_ij.squaredNorm();
        acc.dv_dt += in_arithmetic<T>(phys.wall_force.acceleration(r_ij, r2));
        const T k = T(phys.wall_force.stiffness(r2));
        acc.wall_stiffness = acc.wall_stiffness < k ? k : acc.wall_stiffness;  // std::max, on a device too
    });
    acc.dv_dt += in_arithmetic<T>(phys.gravity);
}

// Source j's terms added to acc when it lies within the support (r2 = |r_ij|^2 < support2).
template <RatesOf What, class PhysicsT, class T, int Dim = PhysicsT::dim>
SURGE_HD void add_source(const PhysicsT& phys, const ParticleRef<Dim>& i, const SourceView<Dim>& s, Index j, Real support2,
                         FluidRates<Dim, T>& acc) {
    const Vec<Dim> r_ij = i.x - s.x[j];
    const Real r2 = r_ij.squaredNorm();
    if (r2 >= support2) return;
    add_pair<What>(phys, acc, make_pair(phys, i, source_of<T>(s, j), in_arithmetic<T>(r_ij), T(r2)));
}

// The loop body of every rate pass, in arithmetic T: positions and r_ij are formed in Real, so a pair's
// geometry keeps its digits however far from the origin it is, and the pair terms then run in T.
template <class PhysicsT, RatesOf What = RatesOf::all, class T = Real, int Dim = PhysicsT::dim>
SURGE_HD FluidRates<Dim, T> fluid_rates(const PhysicsT& phys, const ParticleRef<Dim>& i, const Neighbourhood<Dim>& nb) {
    FluidRates<Dim, T> acc;
    const Real support2 = phys.kernel.support_radius() * phys.kernel.support_radius();
    nb.source_cells.for_each_candidate(i.x, [&](Index j) { add_source<What>(phys, i, nb.sources, j, support2, acc); });
    if constexpr (What == RatesOf::all) add_walls_and_gravity(phys, i, nb, acc);
    return acc;
}

// The same over Verlet lists: row i's fluid neighbours, then the ghosts and dummies near i (the sums
// in another order than the cell pass's, the same pairs while the lists hold).
template <class PhysicsT, RatesOf What = RatesOf::all, class T = Real, int Dim = PhysicsT::dim>
SURGE_HD FluidRates<Dim, T> fluid_rates(const PhysicsT& phys, Index i_slot, const ParticleRef<Dim>& i,
                                        const ListedNeighbourhood<Dim>& nb) {
    FluidRates<Dim, T> acc;
    const Real support2 = phys.kernel.support_radius() * phys.kernel.support_radius();
    for (Index n = nb.row_start[i_slot]; n < nb.row_start[i_slot + 1]; ++n)
        add_source<What>(phys, i, nb.fluid, nb.neighbours[n], support2, acc);
    const bool near = nb.near_walls[i_slot];
    if (near) nb.boundary_cells.for_each_candidate(i.x, [&](Index k) { add_source<What>(phys, i, nb.boundary, k, support2, acc); });
    if constexpr (What == RatesOf::all) add_walls_and_gravity(phys, i, nb, acc, near, i_slot);
    return acc;
}

}  // namespace surge
