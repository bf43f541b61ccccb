// SPDX-License-Identifier: BSD-3-Clause
// Artificial viscosity of Monaghan (1992, Annu. Rev. Astron. Astrophys. 30:543), off unless a scene asks.
//
//   dv_i/dt -= sum_j m_j Pi_ij grad_i W_ij,
//   Pi_ij = (-alpha c0 mu_ij + beta mu_ij^2) / rho_bar_ij   when v_ij . r_ij < 0, else 0,
//   mu_ij = h v_ij . r_ij / (|r_ij|^2 + eta^2),  rho_bar_ij = (rho_i + rho_j) / 2.
#pragma once

#include "interactions/pair.hpp"

namespace surge {

struct ArtificialViscosityMonaghan1992 {
    static constexpr const char* name = "monaghan_1992";
    Real alpha;  // [-]
    Real beta;   // [-]
    Real c0;     // [m/s]
    Real h;      // [m]
    Real eta2;   // 0.01 h^2 [m^2]

    template <int Dim, class T>
    SURGE_HD void pair(FluidRates<Dim, T>& acc, const Pair<Dim, T>& q) const {
        const T vr = q.v_ij.dot(q.r_ij);
        const T mu = h * vr / (q.r2 + eta2);
        const T rho_bar = 0.5 * (q.rho_i + q.rho_j);
        // Only approaching pairs are damped; the others subtract a zero vector (a select, not a branch).
        const T Pi = select(vr < 0.0, T((-alpha * c0 * mu + beta * mu * mu) / rho_bar), T(0.0));
        acc.dv_dt -= q.m_j * Pi * q.grad_W;
    }
};

}  // namespace surge
