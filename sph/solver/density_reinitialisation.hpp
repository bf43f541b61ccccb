// SPDX-License-Identifier: BSD-3-Clause
// Density re-initialisation by a Shepard filter every N steps (Colagrossi & Landrini 2003,
// J. Comput. Phys. 191:448; the SPHysics/DualSPHysics "Shepard filter"), a scene option:
//
//   rho_i <- sum_j (rho_j - rho^H_ji) V_j W_ij / sum_j V_j W_ij,   V_j = m_j / rho_j,
//
// over fluid neighbours j (i itself included), rho^H_ji the hydrostatic offset of Fourtakas et al.
// 2019 (eos/hydrostatic_offset.hpp). Without the offset (rho^H = 0) this is the classic
//   rho_i <- sum_j m_j W_ij / sum_j V_j W_ij.
// Why the offset: the filter averages neighbours of other heights; next to the floor all of them lie
// above, so the plain filter biases the bottom layer low by about rho0 g h / c0^2 each time, and
// repeated every N steps it flattens the hydrostatic profile (dx = 4 mm: some 2 % of the floor
// pressure). Referred to i's height first, still water is a fixed point of the filter.
// Why fluid neighbours only: the Shepard normalisation already corrects for the missing kernel
// volume at a wall, and a mirrored ghost carries its source's density at the wrong height.
#pragma once

#include <vector>

#include "eos/hydrostatic_offset.hpp"
#include "solver/fluid_rates.hpp"
#include "solver/state_updates.hpp"

namespace surge {

struct ShepardDensityFilter {
    int every;               // steps between re-initialisations [-]
    HydrostaticOffset rho_H;

    // The filtered density of a fluid particle at x_i, from the sources of nb.
    template <class Kernel, int Dim>
    SURGE_HD Real density(const Kernel& kernel, const ParticleRef<Dim>& i, const Neighbourhood<Dim>& nb) const {
        const Vec<Dim>& x_i = i.x;
        const Real support2 = kernel.support_radius() * kernel.support_radius();
        const SourceView<Dim>& s = nb.sources;
        Real sum_rho = 0, sum_V = 0;
        nb.source_cells.for_each_candidate(x_i, [&](Index j) {
            if (s.body[j] >= 0) return;
            const Vec<Dim> r_ij = x_i - s.x[j];
            const Real r2 = r_ij.squaredNorm();
            if (r2 >= support2) return;
            const Real VW = s.m[j] / s.rho[j] * kernel.W(std::sqrt(r2));
            sum_rho += VW * (s.rho[j] - rho_H(r_ij[Dim - 1], i.rho, i.p));
            sum_V += VW;
        });
        return sum_rho / sum_V;  // i itself is a source: sum_V > 0
    }

    // Every fluid particle's density replaced by its filtered value, all of them read before any is
    // written, with its flag and pressure (host; `filtered` is scratch).
    template <class Kernel, int Dim>
    void apply(const Kernel& kernel, const Tait& eos, FluidParticles<Dim>& f, const Neighbourhood<Dim>& nb,
               std::vector<Real>& filtered) const {
        const Index n = f.size();
        filtered.resize(n);
#pragma omp parallel for schedule(static)
        for (Index i = 0; i < n; ++i) filtered[i] = density(kernel, particle_ref(f, i), nb);
#pragma omp parallel for schedule(static)
        for (Index i = 0; i < n; ++i) set_density(eos, f, i, filtered[i]);
    }
};

}  // namespace surge
