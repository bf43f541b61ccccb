// SPDX-License-Identifier: BSD-3-Clause
// The updates of one particle that the time schemes are made of (solver/simulation.hpp), written once
// for the host and the device pipeline:
//
//   kick:   v' = v + dt a
//   drift:  x' = x + dt (v_at + dv_XSPH),  rho' = rho + dt D     (positions move with the velocity of
//                                                                 the state the rates were taken at)
//   drift with the acceleration (two-step Verlet, solver/two_step_verlet.hpp):
//           x' = x + dt (v + dv_XSPH) + dt^2/2 a
#pragma once

#include "core/device.hpp"
#include "core/vec.hpp"

namespace surge {

template <int Dim>
SURGE_HD Vec<Dim> kicked(const Vec<Dim>& v, const Vec<Dim>& a, Real dt) {
    return v + dt * a;
}

template <int Dim>
SURGE_HD Vec<Dim> drifted(const Vec<Dim>& x, const Vec<Dim>& v_at, const Vec<Dim>& xsph_dv, Real dt) {
    return x + dt * (v_at + xsph_dv);
}

template <int Dim>
SURGE_HD Vec<Dim> drifted_accelerating(const Vec<Dim>& x, const Vec<Dim>& v, const Vec<Dim>& xsph_dv,
                                       const Vec<Dim>& a, Real dt) {
    return x + dt * (v + xsph_dv) + (0.5 * dt * dt) * a;
}

SURGE_HD Real drifted_density(Real rho, Real drho_dt, Real dt) { return rho + dt * drho_dt; }

}  // namespace surge
