// SPDX-License-Identifier: BSD-3-Clause
// XSPH velocity correction (Monaghan 1989, J. Comput. Phys. 82:1; Liu, Chang & An 2009).
//
//   dx_i/dt = v_i + epsilon sum_j (m_j / rho_bar_ij) (v_j - v_i) W_ij,   rho_bar_ij = (rho_i + rho_j)/2
//
// Particles move with the smoothed velocity; the momentum equation still integrates v.
//
// fluid_only (a scene option; the paper sums over every neighbour): the sum runs over fluid
// neighbours only. A mirrored ghost's velocity is its source's with the normal part reversed, so a
// ghost pair pulls a particle's drift towards the wall's mirror image: the correction is then not
// antisymmetric between real particles and the summed drift is not momentum-neutral.
#pragma once

#include "interactions/pair.hpp"

namespace surge {

struct XsphMonaghan1989 {
    Real epsilon;     // [-]
    bool fluid_only;  // skip ghost neighbours

    template <int Dim, class T>
    SURGE_HD void pair(FluidRates<Dim, T>& acc, const Pair<Dim, T>& q) const {
        const T rho_bar = 0.5 * (q.rho_i + q.rho_j);
        // A skipped ghost subtracts a zero vector, which leaves the sum as it is: a select, not a branch.
        const T w = epsilon * q.m_j / rho_bar * q.W;
        acc.xsph_dv -= (fluid_only ? select(q.j_is_boundary, T(0.0), w) : w) * q.v_ij;
    }
};

}  // namespace surge
