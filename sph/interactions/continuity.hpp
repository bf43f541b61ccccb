// SPDX-License-Identifier: BSD-3-Clause
// Continuity equation for the density (Monaghan 1992; Liu, Chang & An 2009, eq. 5).
//
//   drho_i/dt = sum_j m_j v_ij . grad_i W_ij
#pragma once

#include "interactions/pair.hpp"

namespace surge {

struct ContinuityDensity {
    template <int Dim, class T>
    SURGE_HD void pair(FluidRates<Dim, T>& acc, const Pair<Dim, T>& q) const {
        acc.drho_dt += q.m_j * q.v_ij.dot(q.grad_W);
    }
};

}  // namespace surge
