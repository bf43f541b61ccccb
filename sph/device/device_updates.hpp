// SPDX-License-Identifier: BSD-3-Clause
// The state updates of the time schemes (solver/state_updates.hpp) as device launches over flat arrays,
// each calling integrate/kick_drift.hpp's per-particle equations and the Tait update.
#pragma once

#include <cstdint>

#include "device/lambda.hpp"
#include "eos/tait.hpp"
#include "integrate/kick_drift.hpp"
#include "interactions/pair.hpp"

namespace surge {

// Where a state update reads (base, at: the state the rates were taken at) and writes (out, which may
// be base: each particle reads before it writes).
template <int Dim>
struct UpdateArrays {
    const Vec<Dim>* base_x;
    const Vec<Dim>* base_v;
    const Real* base_rho;
    const Vec<Dim>* at_v;
    Vec<Dim>* x;
    Vec<Dim>* v;  // null: velocities not written
    Real* rho;
    Real* p;
    std::uint8_t* free_surface;
};

// x, rho = base + dt (at.v + XSPH, D), with the Tait update; with u.v: v = base.v + dt a as well.
template <class Backend, int Dim>
void advance_on_device(const Tait& eos, UpdateArrays<Dim> u, const FluidRates<Dim>* r, Real dt, Index n) {
    Backend::for_each(n, SURGE_LAMBDA(Index i) {
        const Vec<Dim> x = drifted(u.base_x[i], u.at_v[i], r[i].xsph_dv, dt);
        const DensityUpdate d = eos.update(drifted_density(u.base_rho[i], r[i].drho_dt, dt));
        if (u.v) u.v[i] = kicked(u.base_v[i], r[i].dv_dt, dt);
        u.x[i] = x;
        u.free_surface[i] = d.free_surface;
        u.rho[i] = d.rho;
        u.p[i] = d.p;
    });
}

// Verlet's half state: half.v = v + dt a; half.x, half.rho = x, rho + dt (half.v + XSPH, D).
template <class Backend, int Dim>
void verlet_half_state_on_device(const Tait& eos, UpdateArrays<Dim> u, const FluidRates<Dim>* r, Real dt, Index n) {
    Backend::for_each(n, SURGE_LAMBDA(Index i) {
        u.v[i] = kicked(u.base_v[i], r[i].dv_dt, dt);
        u.x[i] = drifted(u.base_x[i], u.v[i], r[i].xsph_dv, dt);
        const DensityUpdate d = eos.update(drifted_density(u.base_rho[i], r[i].drho_dt, dt));
        u.free_surface[i] = d.free_surface;
        u.rho[i] = d.rho;
        u.p[i] = d.p;
    });
}

// v += dt a
template <class Backend, int Dim>
void kick_on_device(Vec<Dim>* v, const FluidRates<Dim>* r, Real dt, Index n) {
    Backend::for_each(n, SURGE_LAMBDA(Index i) { v[i] = kicked(v[i], r[i].dv_dt, dt); });
}

}  // namespace surge
