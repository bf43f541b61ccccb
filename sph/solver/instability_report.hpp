// SPDX-License-Identifier: BSD-3-Clause
// What a stopped run's message says beyond the failure itself: the particles with the largest
// accelerations and how far the total energy rose before it failed.
#pragma once

#include <algorithm>
#include <cmath>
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

// The particles with the largest accelerations, where they are and how fast they go.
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
          << " m/s^2, |v| = " << f.v[i].norm() << " m/s, rho = " << f.rho[i] << " kg/m^3";
    }
    return s.str();
}

}  // namespace surge
