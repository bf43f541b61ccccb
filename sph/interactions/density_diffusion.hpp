// SPDX-License-Identifier: BSD-3-Clause
// Density diffusion, the delta-SPH term of Molteni & Colagrossi (2009, Comput. Phys. Commun. 180:861),
// a scene option (off in the founding paper's method):
//
//   drho_i/dt += delta h c0 sum_j psi_ij . grad_i W_ij V_j,
//   psi_ij = 2 (rho_j - rho_i) (x_j - x_i) / (|r_ij|^2 + eta^2),   V_j = m_j / rho_j,   delta ~ 0.1.
//
// It smooths the high-frequency density (and so pressure) noise of the continuity equation. Known
// limitation: near the free surface it is not hydrostatically neutral (Fourtakas et al. 2019).
#pragma once

#include "interactions/pair.hpp"

namespace surge {

struct DensityDiffusionMolteni2009 {
    static constexpr const char* name = "molteni_colagrossi_2009";
    Real delta;  // [-]
    Real h;      // [m]
    Real c0;     // [m/s]
    Real eta2;   // 0.01 h^2 [m^2]

    template <int Dim, class T>
    SURGE_HD void pair(FluidRates<Dim, T>& acc, const Pair<Dim, T>& q) const {
        // (x_j - x_i) . grad_i W = -r_ij . grad_W >= 0, so the term moves rho_i towards rho_j.
        const T psi_dot_grad = 2.0 * (q.rho_j - q.rho_i) * (-q.r_ij.dot(q.grad_W)) / (q.r2 + eta2);
        acc.drho_dt += delta * h * c0 * psi_dot_grad * q.m_j / q.rho_j;
    }
};

}  // namespace surge
