// SPDX-License-Identifier: BSD-3-Clause
// Density difference of still water between two heights, the part of rho_j - rho_i that hydrostatics
// alone explains (the correction of Fourtakas et al. 2019, Comput. Fluids 190:346, eq. 13):
//
//   rho^H_ji = rho_i g z_ij / c_i^2,   z_ij = z_i - z_j  (j below i: rho^H_ji > 0),
//   c_i^2 = dp/drho of the Tait law at rho_i = c0^2 (rho_i/rho0)^(gamma-1) = c0^2 rho0 (1 + p_i/B) / rho_i.
//
// This is the equilibrium of the SPH momentum equation, grad p = rho g, through the Tait law, to
// first order in z_ij (the next term is g z / c^2 ~ 1e-4 of it across a kernel support). Fourtakas'
// own form, rho0 [(1 + rho0 g z_ij / B)^(1/gamma) - 1], is the same linearised about rho0 instead of
// rho_i: at 0.2 m depth it leaves (gamma - 1)(rho_i/rho0 - 1) = 2 % of the gradient uncorrected.
// c_i^2 comes from p_i, so a pair pays one division and no pow().
#pragma once

#include "core/device.hpp"
#include "core/vec.hpp"

namespace surge {

struct HydrostaticOffset {
    Real g_over_c0sq_rho0;  // g / (c0^2 rho0) [m^2/kg / m]; 0: no offset
    Real inv_B;             // 1 / B [1/Pa]

    // rho^H_ji [kg/m^3] for a height difference z_ij = z_i - z_j [m], at particle i's rho_i, p_i.
    template <class T>
    SURGE_HD T operator()(T z_ij, T rho_i, T p_i) const {
        return g_over_c0sq_rho0 * rho_i * rho_i * z_ij / (1.0 + p_i * inv_B);
    }
};

}  // namespace surge
