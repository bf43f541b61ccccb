// SPDX-License-Identifier: BSD-3-Clause
// The two-step Verlet scheme (Verlet 1967; the "Verlet" scheme of DualSPHysics, Crespo et al. 2015,
// Comput. Phys. Commun. 187): one rate evaluation per step, F^n = (a, D, dv_XSPH) at state n.
//   x^{n+1}   = x^n + dt_n (v^n + dv_XSPH^n) + dt_n^2/2 a^n
//   v^{n+1}   = v^{n-1} + (dt_{n-1} + dt_n) a^n
//   rho^{n+1} = rho^{n-1} + (dt_{n-1} + dt_n) D^n
// On the first step, and on every N-th, the first-order step v^{n+1} = v^n + dt_n a^n,
// rho^{n+1} = rho^n + dt_n D^n instead: the centred update alone leaves the even and odd steps
// uncoupled (its computational mode), and this ties them together again. DualSPHysics writes 2 dt_n
// for dt_{n-1} + dt_n; the sum is the interval the centred difference spans, so the update stays
// consistent while dt changes; the two agree when dt is constant. For the acoustic pair (rho, v)
// the centred update is neutrally stable for w dt <= 1, half of kick-drift-kick Verlet's bound.
#pragma once

#include <vector>

#include "eos/tait.hpp"
#include "integrate/kick_drift.hpp"
#include "interactions/pair.hpp"
#include "particles/fluid_particles.hpp"
#include "solver/state_updates.hpp"

namespace surge {

// What the centred update needs of the step before: v^{n-1}, rho^{n-1} and dt_{n-1}, kept in the
// fluid's order.
template <int Dim>
struct TwoStepHistory {
    std::vector<Vec<Dim>> v;  // v^{n-1} [m/s]
    std::vector<Real> rho;    // rho^{n-1} [kg/m^3]
    Real dt = 0;              // dt_{n-1} [s]

    template <class A>
    void archive(A& a) {
        a(v, rho, dt);
    }

    void permute(const std::vector<Index>& order) {
        reorder(v, order);
        reorder(rho, order);
    }

    void keep_only(const std::vector<char>& keep) {
        retain(v, keep);
        retain(rho, keep);
    }
};

// f goes from state n to n+1 with the rates r of state n, and h from n-1 to n.
template <int Dim>
void two_step_update(const Tait& eos, FluidParticles<Dim>& f, TwoStepHistory<Dim>& h,
                     const std::vector<FluidRates<Dim>>& r, Real dt, bool first_order) {
    const Real span = first_order ? dt : h.dt + dt;
    const Index n = f.size();
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) {
        const Vec<Dim> v_n = f.v[i];
        const Real rho_n = f.rho[i];
        f.x[i] = drifted_accelerating(f.x[i], v_n, r[i].xsph_dv, r[i].dv_dt, dt);
        f.v[i] = kicked(first_order ? v_n : h.v[i], r[i].dv_dt, span);
        f.rho[i] = drifted_density(first_order ? rho_n : h.rho[i], r[i].drho_dt, span);
        h.v[i] = v_n;
        h.rho[i] = rho_n;
    }
    set_densities(eos, f);
    h.dt = dt;
}

}  // namespace surge
