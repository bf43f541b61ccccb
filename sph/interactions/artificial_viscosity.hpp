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

    template <int Dim>
    SURGE_HD void pair(FluidRates<Dim>& acc, const Pair<Dim>& q) const {
        const Real vr = q.v_ij.dot(q.r_ij);
        if (vr >= 0.0) return;  // only approaching pairs are damped
        const Real mu = h * vr / (q.r2 + eta2);
        const Real rho_bar = 0.5 * (q.rho_i + q.rho_j);
        const Real Pi = (-alpha * c0 * mu + beta * mu * mu) / rho_bar;
        acc.dv_dt -= q.m_j * Pi * q.grad_W;
    }
};

}  // namespace surge
