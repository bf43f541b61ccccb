// SPDX-License-Identifier: BSD-3-Clause
// The updates of a whole fluid state that the time schemes are made of (solver/simulation.hpp), each a
// parallel loop over the particles of integrate/kick_drift.hpp's per-particle equations; and the
// extremes the time step is bounded by.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "eos/tait.hpp"
#include "integrate/kick_drift.hpp"
#include "integrate/time_step.hpp"
#include "interactions/pair.hpp"
#include "particles/fluid_particles.hpp"

namespace surge {

// rho of particle i becomes rho (the free-surface rule applied), with its pressure.
template <int Dim>
void set_density(const Tait& eos, FluidParticles<Dim>& f, Index i, Real rho) {
    const DensityUpdate u = eos.update(rho);
    f.free_surface[i] = u.free_surface;
    f.rho[i] = u.rho;
    f.p[i] = u.p;
}

// Every particle's density from the continuity value in f.rho, as set_density gives it, in vectorised
// sweeps (eos/tait.hpp).
template <int Dim>
void set_densities(const Tait& eos, FluidParticles<Dim>& f) {
    const Index n = f.size();
    constexpr Index block = 1024;
#pragma omp parallel for schedule(static)
    for (Index b = 0; b < n; b += block) eos.update_many(&f.rho[b], &f.p[b], &f.free_surface[b], std::min(block, n - b));
}

// f.v += dt a
template <int Dim>
void kick(FluidParticles<Dim>& f, const std::vector<FluidRates<Dim>>& rates, Real dt) {
    const Index n = f.size();
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) f.v[i] = kicked(f.v[i], rates[i].dv_dt, dt);
}

// out.x = base.x + dt (at.v + XSPH), out.rho = base.rho + dt D: positions and density move together
// with at's velocity. out may be base.
template <int Dim>
void drift(const Tait& eos, const FluidParticles<Dim>& base, const FluidParticles<Dim>& at,
           const std::vector<FluidRates<Dim>>& rates, Real dt, FluidParticles<Dim>& out) {
    const Index n = base.size();
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) {
        out.x[i] = drifted(base.x[i], at.v[i], rates[i].xsph_dv, dt);
        out.rho[i] = drifted_density(base.rho[i], rates[i].drho_dt, dt);
    }
    set_densities(eos, out);
}

// out = base + dt F, with F the rates evaluated at state `at`: positions move with at's velocity plus
// its XSPH correction. out may be base (each particle reads before it writes).
template <int Dim>
void advance(const Tait& eos, const FluidParticles<Dim>& base, const FluidParticles<Dim>& at,
             const std::vector<FluidRates<Dim>>& rates, Real dt, FluidParticles<Dim>& out) {
    drift(eos, base, at, rates, dt, out);
    const Index n = base.size();
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) out.v[i] = kicked(base.v[i], rates[i].dv_dt, dt);
}

// The largest |v| and |a| from the largest squares: a correctly rounded square root is monotonic, so
// sqrt(max |v|^2) is the largest of the norms to the bit, at two square roots in all instead of two a particle.
template <int Dim>
StateExtremes extremes(const FluidParticles<Dim>& f, const std::vector<FluidRates<Dim>>& r) {
    Real v2 = 0, a2 = 0, k = 0;
#pragma omp parallel for reduction(max : v2, a2, k)
    for (Index i = 0; i < f.size(); ++i) {
        v2 = std::max(v2, f.v[i].squaredNorm());
        a2 = std::max(a2, r[i].dv_dt.squaredNorm());
        k = std::max(k, r[i].wall_stiffness);
    }
    return {std::sqrt(v2), std::sqrt(a2), k};
}

}  // namespace surge
