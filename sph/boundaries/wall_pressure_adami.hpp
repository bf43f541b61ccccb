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
#include "eos/tait.hpp"
#include "solver/neighbourhood.hpp"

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
        const Real p = (s.pW + gravity.dot(s.rho_rW)) / s.W;
        return 0.0 < p ? p : 0.0;  // std::max(0.0, p), on a device too
    }

    // p_w of the dummy at x_w from the fluid slots (body < 0) of a source block in cell order.
    template <class Kernel>
    SURGE_HD Real pressure_at(const Kernel& kernel, const SourceView<Dim>& src, const CellRanges<Dim>& cells,
                              const Vec<Dim>& x_w) const {
        using std::sqrt;
        const Real support2 = kernel.support_radius() * kernel.support_radius();
        Sums sums;
        cells.for_each_candidate(x_w, [&](Index j) {
            if (src.body[j] >= 0) return;
            const Vec<Dim> r_wf = x_w - src.x[j];
            const Real r2 = r_wf.squaredNorm();
            if (r2 < support2) add(sums, kernel.W(sqrt(r2)), src.p[j], src.rho[j], r_wf);
        });
        return pressure(sums);
    }
};

// What a dummy of volume V_w [m^Dim] carries into the source block at pressure p_w.
struct DummyFields {
    Real p, rho, m, p_rho2;
};

SURGE_HD DummyFields dummy_fields(const Tait& eos, Real p_w, Real V_w) {
    const Real rho_w = eos.density(p_w);
    return {p_w, rho_w, rho_w * V_w, p_w / (rho_w * rho_w)};
}

}  // namespace surge
