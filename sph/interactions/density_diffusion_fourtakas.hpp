// SPDX-License-Identifier: BSD-3-Clause
// Density diffusion with the hydrostatic correction of Fourtakas, Dominguez, Vacondio & Rogers (2019,
// Comput. Fluids 190:346), DualSPHysics' "DDT type 2", a scene option:
//
//   drho_i/dt += delta h c0 sum_j psi_ij . grad_i W_ij V_j,   V_j = m_j / rho_j,
//   psi_ij = 2 (rho_j - rho_i - rho^H_ji) (x_j - x_i) / (|r_ij|^2 + eta^2),
//   rho^H_ji = rho_i g z_ij / c_i^2, the hydrostatic density difference linearised about i
//   (Fourtakas' rho0 [(1 + rho0 g z_ij / B)^(1/gamma) - 1] linearises it about rho0; eos/hydrostatic_offset.hpp).
//
// Molteni & Colagrossi's term drives rho towards its neighbours' mean, which in still water is not the
// hydrostatic profile; subtracting the hydrostatic part makes the term vanish for water at rest.
// Mirrored ghosts are left out (fluid neighbours only, as DualSPHysics does for its boundary
// particles): a ghost carries its source's density at a mirrored height, so rho_g - rho_i - rho^H is
// not zero at rest and the floor would be forced to d rho/dn = 0 (measured with Molteni's term over the
// ghosts: still-water wall pressure -17.8 %, stability/README.md).
#pragma once

#include "eos/hydrostatic_offset.hpp"
#include "interactions/pair.hpp"

namespace surge {

struct DensityDiffusionFourtakas2019 {
    static constexpr const char* name = "fourtakas_2019";
    Real delta;  // [-]
    Real h;      // [m]
    Real c0;     // [m/s]
    Real eta2;   // 0.01 h^2 [m^2]
    HydrostaticOffset rho_H;

    template <int Dim, class T>
    SURGE_HD void pair(FluidRates<Dim, T>& acc, const Pair<Dim, T>& q) const {
        const T rho_T = q.rho_j - q.rho_i - rho_H(q.r_ij[Dim - 1], q.rho_i, q.p_i);
        // (x_j - x_i) . grad_i W = -r_ij . grad_W >= 0, so the term moves rho_i towards rho_j - rho^H_ji.
        const T psi_dot_grad = 2.0 * rho_T * (-q.r_ij.dot(q.grad_W)) / (q.r2 + eta2);
        // Ghosts are skipped: they add zero, which leaves the sum as it is (a select, not a branch).
        acc.drho_dt += select(q.j_is_boundary, T(0.0), T(delta * h * c0 * psi_dot_grad * q.m_j / q.rho_j));
    }
};

}  // namespace surge
