// SPDX-License-Identifier: BSD-3-Clause
// Laminar viscosity of Lo & Shao (2002, Appl. Ocean Res. 24:275), as in Liu, Chang & An 2009, eq. 6.
//
//   dv_i/dt += sum_j 4 m_j (mu_i + mu_j) (r_ij . grad_i W_ij) / ((rho_i + rho_j)^2 (|r_ij|^2 + eta^2)) v_ij
//   mu = rho nu,  eta^2 = 0.01 h^2 keeps the term finite as r -> 0.
#pragma once

#include "interactions/pair.hpp"

namespace surge {

struct LaminarViscosityLoShao2002 {
    static constexpr const char* name = "lo_shao_2002";
    Real nu;    // kinematic viscosity [m^2/s]
    Real eta2;  // 0.01 h^2 [m^2]

    template <int Dim, class T>
    SURGE_HD void pair(FluidRates<Dim, T>& acc, const Pair<Dim, T>& q) const {
        const T mu_sum = nu * (q.rho_i + q.rho_j);
        const T rho_sum = q.rho_i + q.rho_j;
        const T coeff = 4.0 * q.m_j * mu_sum * q.r_ij.dot(q.grad_W) / (rho_sum * rho_sum * (q.r2 + eta2));
        acc.dv_dt += coeff * q.v_ij;
    }
};

}  // namespace surge
