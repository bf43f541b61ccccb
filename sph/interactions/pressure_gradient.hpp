// SPDX-License-Identifier: BSD-3-Clause
// Symmetric pressure gradient (Monaghan 1992; Liu, Chang & An 2009, eq. 6, first term).
//
//   dv_i/dt = - sum_j m_j (p_i / rho_i^2 + p_j / rho_j^2) grad_i W_ij
//
// Antisymmetric in i <-> j, so m_i a_ij + m_j a_ji = 0: linear momentum is conserved pair by pair.
#pragma once

#include "interactions/pair.hpp"

namespace surge {

struct SymmetricPressureGradient {
    template <int Dim, class T>
    SURGE_HD void pair(FluidRates<Dim, T>& acc, const Pair<Dim, T>& q) const {
        const T coeff = q.p_rho2_i + q.p_rho2_j;  // p_i / rho_i^2 + p_j / rho_j^2
        acc.dv_dt -= q.m_j * coeff * q.grad_W;
    }
};

}  // namespace surge
