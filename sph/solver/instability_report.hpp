// SPDX-License-Identifier: BSD-3-Clause
// What a stopped run's message says beyond the failure itself: the particles with the largest
// accelerations, with what their fluid neighbourhood says of a clump, and how far the total energy rose
// before it failed.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "measure/diagnostics.hpp"

namespace surge {

inline double total_energy(const Diagnostics& d) { return d.kinetic_energy + d.potential_energy + d.elastic_energy; }

// How far the total energy has risen above its start: a scheme that gains energy (XSPH, the
// predictor-corrector or the two-step Verlet without dissipation; stability/README.md) ends in one of
// the guard rails' failures.
template <int Dim>
std::string energy_history(const FluidParticles<Dim>& f, const DiagnosticsParams& params, std::optional<double> initial) {
    if (!initial || *initial == 0) return "";
    const double rise = total_energy(diagnostics(f, params)) / *initial - 1.0;
    std::ostringstream s;
    s.precision(3);
    s << "\n  total energy (kinetic + potential + elastic) " << (rise >= 0 ? "+" : "") << 100 * rise << " % of its start";
    if (rise > 0.01)
        s << ": the run gained energy before it failed (sources: XSPH, or the predictor-corrector or the "
             "two-step Verlet without dissipation; stability/README.md)";
    return s.str();
}

// What the fluid around particle i says of a clump: its fluid neighbours within 2h, the nearest of them,
// and, with XSPH, its weight epsilon sum_j (m_j / rho_bar_ij) W_ij over them (interactions/xsph.hpp).
// Inside the fluid on a regular lattice at h = 1.3 dx it is about 0.37 at epsilon = 0.5; above 1 the
// XSPH drift, v_i (1 - weight) + the neighbours' share, runs against the particle's own velocity: a
// force on it then speeds it up without moving it away (a particle clump's blow-up, found on the modern
// preset at 1 mm; stability/README.md, "What stops a run"). By brute force: it runs for a stopped run's few particles only.
template <class PhysicsT, int Dim>
std::string fluid_neighbourhood(const PhysicsT& phys, const FluidParticles<Dim>& f, Index i) {
    const double h = phys.kernel.support_radius() / 2, r_max = 2 * h;
    long n = 0;
    double nearest = std::numeric_limits<double>::infinity(), weight = 0;
    for (Index j = 0; j < f.size(); ++j) {
        const double r = (f.x[i] - f.x[j]).norm();
        if (j == i || !(r < r_max)) continue;
        ++n;
        nearest = std::min(nearest, r);
        if constexpr (requires { phys.xsph.epsilon; })
            weight += phys.xsph.epsilon * f.m[j] / (0.5 * (f.rho[i] + f.rho[j])) * phys.kernel.W(r);
    }
    std::ostringstream s;
    s.precision(3);
    s << "\n      " << n << " fluid neighbours within 2h";
    if (n > 0) s << ", the nearest at " << nearest / h << " h";
    if constexpr (requires { phys.xsph.epsilon; }) {
        s << ", XSPH weight " << weight;
        if (weight > 1) s << " (above 1: its XSPH drift runs against its own velocity)";
    }
    return s.str();
}

// The particles with the largest accelerations, where they are, how fast they go, and their fluid
// neighbourhood.
template <class Sim>
std::string worst_particles(Sim& sim) {
    sim.refresh();
    const auto& r = sim.rates();
    const auto& f = sim.fluid();
    if (r.size() != static_cast<std::size_t>(f.size())) return "";
    std::vector<Index> idx(f.size());
    for (Index i = 0; i < f.size(); ++i) idx[i] = i;
    const std::size_t k = std::min<std::size_t>(3, idx.size());
    auto accel = [&](Index i) { return r[i].dv_dt.norm(); };
    std::partial_sort(idx.begin(), idx.begin() + k, idx.end(), [&](Index a, Index b) {
        const double aa = accel(a), ab = accel(b);
        return std::isnan(aa) ? !std::isnan(ab) || a < b : aa > ab;
    });
    std::ostringstream s;
    s.precision(4);
    s << "\n  largest accelerations:";
    for (std::size_t n = 0; n < k; ++n) {
        const Index i = idx[n];
        s << "\n    particle id " << f.id[i] << " at (" << f.x[i].transpose() << ") m, |a| = " << accel(i)
          << " m/s^2, |v| = " << f.v[i].norm() << " m/s, rho = " << f.rho[i] << " kg/m^3"
          << fluid_neighbourhood(sim.physics(), f, i);
    }
    return s.str();
}

}  // namespace surge
