// SPDX-License-Identifier: BSD-3-Clause
// Both sides of a fluid pair in one evaluation of the pair terms: i's side q in lane 0 and j's side
// swapped(q, m_i) in lane 1 of the arithmetic Double2 (core/double2.hpp), with i's and j's rates so far
// as the lanes' accumulators:
//
//   (acc_i, acc_j) += terms((q, swapped(q, m_i)))        lane by lane
//
// Each lane performs exactly the operations the terms perform in Real on that side alone, so acc_i and
// acc_j come out bit for bit as add_pair(acc_i, q) and add_pair(acc_j, swapped(q, m_i)) leave them; the
// hardware does each operation of the two sides as one, the divisions included (bench/README.md, eighth
// round). The pair's geometry, kernel and gradient stay computed once, in Real.
#pragma once

#include "core/double2.hpp"
#include "solver/fluid_rates.hpp"

namespace surge {

template <int Dim>
[[gnu::always_inline]] inline SmallVec<Dim, Double2> side_by_side(const Vec<Dim>& a, const Vec<Dim>& b) {
    SmallVec<Dim, Double2> v;
    for (int k = 0; k < Dim; ++k) v.c[k] = Double2(a[k], b[k]);
    return v;
}

template <int Dim>
[[gnu::always_inline]] inline FluidRates<Dim, Double2> side_by_side(const FluidRates<Dim>& a, const FluidRates<Dim>& b) {
    FluidRates<Dim, Double2> r;
    r.dv_dt = side_by_side(a.dv_dt, b.dv_dt);
    r.drho_dt = Double2(a.drho_dt, b.drho_dt);
    r.xsph_dv = side_by_side(a.xsph_dv, b.xsph_dv);
    r.wall_stiffness = Double2(a.wall_stiffness, b.wall_stiffness);
    return r;
}

// Lane k of r.
template <int Dim>
[[gnu::always_inline]] inline FluidRates<Dim> lane(const FluidRates<Dim, Double2>& r, int k) {
    FluidRates<Dim> out;
    for (int a = 0; a < Dim; ++a) {
        out.dv_dt[a] = r.dv_dt[a].lane(k);
        out.xsph_dv[a] = r.xsph_dv[a].lane(k);
    }
    out.drho_dt = r.drho_dt.lane(k);
    out.wall_stiffness = r.wall_stiffness.lane(k);
    return out;
}

// Pair a in lane 0, b in lane 1; both fluid pairs (j_is_boundary false in each).
template <int Dim>
[[gnu::always_inline]] inline Pair<Dim, Double2> side_by_side(const Pair<Dim>& a, const Pair<Dim>& b) {
    Pair<Dim, Double2> q;
    q.r_ij = side_by_side(a.r_ij, b.r_ij);
    q.v_ij = side_by_side(a.v_ij, b.v_ij);
    q.grad_W = side_by_side(a.grad_W, b.grad_W);
    q.r2 = Double2(a.r2, b.r2);
    q.W = Double2(a.W, b.W);
    q.m_j = Double2(a.m_j, b.m_j);
    q.rho_i = Double2(a.rho_i, b.rho_i);
    q.rho_j = Double2(a.rho_j, b.rho_j);
    q.p_i = Double2(a.p_i, b.p_i);
    q.p_j = Double2(a.p_j, b.p_j);
    q.p_rho2_i = Double2(a.p_rho2_i, b.p_rho2_i);
    q.p_rho2_j = Double2(a.p_rho2_j, b.p_rho2_j);
    q.j_is_boundary = false;
    return q;
}

// Fluid pair q's terms added to i's rates acc_i and, from j's side (neighbour i of mass m_i), to acc_j.
// Inlined, with all it calls (the caller's loop is flattened, solver/pairwise_rates.hpp): the lanes only
// pay in registers, and GCC's size limits otherwise leave calls that pass them through memory (measured:
// the pass 2.4 times slower).
template <RatesOf What, class PhysicsT, int Dim = PhysicsT::dim>
[[gnu::always_inline]] inline void add_pair_both_sides(const PhysicsT& phys, FluidRates<Dim>& acc_i, FluidRates<Dim>& acc_j, const Pair<Dim>& q, Real m_i) {
    FluidRates<Dim, Double2> acc = side_by_side(acc_i, acc_j);
    add_pair<What>(phys, acc, side_by_side(q, swapped(q, m_i)));
    acc_i = lane(acc, 0);
    acc_j = lane(acc, 1);
}

}  // namespace surge
