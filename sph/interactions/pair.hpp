// SPDX-License-Identifier: BSD-3-Clause
// What a pair term sees of particle i, its neighbour j and their geometry, and what it adds to.
//
// Conventions (ARCHITECTURE.md): i is the particle being updated, j its neighbour,
// r_ij = x_i - x_j, v_ij = v_i - v_j, grad_W = grad_i W(|r_ij|, h).
#pragma once

#include "core/device.hpp"
#include "core/arithmetic.hpp"
#include "core/vec.hpp"

namespace surge {

// T is the arithmetic of the pair: Real on the host, float or double on a device (core/arithmetic.hpp).
template <int Dim, class T = Real>
struct Pair {
    VecOf<Dim, T> r_ij;
    VecOf<Dim, T> v_ij;
    VecOf<Dim, T> grad_W;
    T r2;
    T W;
    T m_j;
    T rho_i, rho_j;
    T p_i, p_j;
    T p_rho2_i, p_rho2_j;      // p / rho^2, computed once per particle rather than per pair
    bool j_is_boundary;        // j is not fluid: a mirrored ghost (Type II) or a wall dummy particle
};

// The pair as j sees it: r_ji = -r_ij, v_ji = -v_ij, grad_j W_ji = -grad_i W_ij (each negation exact), the two
// particles' fields exchanged, m_i the neighbour's mass. i is fluid, so j's neighbour is no boundary. A term
// called with it gives bit for bit what j's own neighbour loop would give for i.
template <int Dim, class T>
SURGE_HD Pair<Dim, T> swapped(const Pair<Dim, T>& q, T m_i) {
    Pair<Dim, T> s = q;
    s.r_ij = -q.r_ij;
    s.v_ij = -q.v_ij;
    s.grad_W = -q.grad_W;
    s.m_j = m_i;
    s.rho_i = q.rho_j;
    s.rho_j = q.rho_i;
    s.p_i = q.p_j;
    s.p_j = q.p_i;
    s.p_rho2_i = q.p_rho2_j;
    s.p_rho2_j = q.p_rho2_i;
    s.j_is_boundary = false;
    return s;
}

// Rates of one fluid particle, summed over its neighbours.
template <int Dim, class T = Real>
struct FluidRates {
    VecOf<Dim, T> dv_dt = VecOf<Dim, T>::Zero();     // [m/s^2]
    T drho_dt = T(0.0);                              // [kg/m^3/s]
    VecOf<Dim, T> xsph_dv = VecOf<Dim, T>::Zero();   // XSPH velocity correction [m/s]
    T wall_stiffness = T(0.0);                       // largest Type I wall stiffness felt [1/s^2]

    template <class A>
    void archive(A& a) {
        a(dv_dt, drho_dt, xsph_dv, wall_stiffness);
    }
};

// A switched-off term: a type whose pair contribution is nothing (Oceananigans' `Nothing`).
struct Off {
    static constexpr const char* name = "none";
    template <int Dim, class T>
    SURGE_HD void pair(FluidRates<Dim, T>&, const Pair<Dim, T>&) const {}
};

}  // namespace surge
