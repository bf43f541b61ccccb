// SPDX-License-Identifier: BSD-3-Clause
// Generalised wall boundary condition of Adami, Hu & Adams (2012, J. Comput. Phys. 231:7057, eq. 27),
// a scene option ([walls.adami_2012]) in place of Lennard-Jones walls and mirrored ghosts:
//
//   p_w = [ sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf ] / sum_f W_wf,   r_wf = x_w - x_f,
//   rho_w = rho(p_w) through the Tait law,   m_w = rho_w V_w,   v_w = 0 (fixed walls, a_w = 0),
//
// over the fluid particles f within the support of dummy particle w. The wall then carries the fluid's
// pressure, hydrostatic part included, so that still water rests on it with no repulsive force and a
// pressure sensor can read the wall face itself. Tension is not extrapolated (p_w >= 0): a wall that
// pulled on the fluid would hold splashes to it. A dummy with no fluid in reach gets p_w = 0.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/device.hpp"
#include "core/vec.hpp"

namespace surge {

template <int Dim>
struct WallPressureAdami2012 {
    Vec<Dim> gravity;  // [m/s^2]

    struct Sums {
        Real W = 0;                        // sum_f W_wf [1/m^Dim]
        Real pW = 0;                       // sum_f p_f W_wf
        Vec<Dim> rho_rW = Vec<Dim>::Zero();  // sum_f rho_f r_wf W_wf
    };

    SURGE_HD static void add(Sums& s, Real W, Real p_f, Real rho_f, const Vec<Dim>& r_wf) {
        s.W += W;
        s.pW += p_f * W;
        s.rho_rW += (rho_f * W) * r_wf;
    }

    // p_w [Pa] from the sums over the fluid.
    SURGE_HD Real pressure(const Sums& s) const {
        if (!(s.W > 0)) return 0.0;
        return std::max(0.0, (s.pW + gravity.dot(s.rho_rW)) / s.W);
    }
};

}  // namespace surge
