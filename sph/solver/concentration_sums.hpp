// SPDX-License-Identifier: BSD-3-Clause
// grad C_i and div r_i of every fluid particle (solver/particle_shifting.hpp), summed over all its
// sources within 2h, before any particle is shifted:
//
//   over cells:  the sources a search keeps them in (FaceSources: the combined block, or the lists'
//                fluid view and their block of ghosts and dummies), searched around x_i
//   over lists:  the fluid neighbours from i's row, the ghosts and dummies from the boundary cells for
//                the particles near the walls (as the rate pass reads them: solver/fluid_rates.hpp)
//
// Half rows (pairs once) list each fluid pair once: both sides are summed from it, each thread into an
// array of its own over its static share of the rows, and the arrays are added in thread order, so the
// sums repeat on the same thread count and differ by round-off between counts (as the rate pass's do).
// ShiftingPass: those sums, then the shift of every particle.
#pragma once

#include <omp.h>

#include <vector>

#include "solver/neighbourhood.hpp"
#include "solver/particle_shifting.hpp"

namespace surge {

// i's sums over the sources a search keeps them in, one view after the other.
template <class Kernel, int Dim>
ConcentrationGradient<Dim> concentration_at(const Kernel& kernel, const Vec<Dim>& x_i, const FaceSources<Dim>& in) {
    ConcentrationGradient<Dim> s;
    const Real support2 = kernel.support_radius() * kernel.support_radius();
    for (int k = 0; k < in.parts; ++k) {
        const SourceView<Dim>& src = in.src[k];
        in.cells[k].for_each_candidate(x_i, [&](Index j) {
            const Vec<Dim> r_ij = x_i - src.x[j];
            const Real r2 = r_ij.squaredNorm();
            if (r2 < support2) s.add(kernel, r_ij, r2, src.m[j] / src.rho[j]);
        });
    }
    return s;
}

template <class Kernel, int Dim>
void concentration_sums(const Kernel& kernel, const std::vector<Vec<Dim>>& x, const FaceSources<Dim>& in,
                        std::vector<ConcentrationGradient<Dim>>& sums) {
    const Index n = static_cast<Index>(x.size());
    sums.resize(n);
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) sums[i] = concentration_at(kernel, x[i], in);
}

// Over Verlet lists of n fluid particles; half: the rows hold j > i only. `partial`: scratch.
template <class Kernel, int Dim>
void concentration_sums(const Kernel& kernel, const ListedNeighbourhood<Dim>& nb, Index n, bool half,
                        std::vector<ConcentrationGradient<Dim>>& sums,
                        std::vector<std::vector<ConcentrationGradient<Dim>>>& partial) {
    const Real support2 = kernel.support_radius() * kernel.support_radius();
    const SourceView<Dim>& f = nb.fluid;
    const int threads = omp_get_max_threads();
    sums.resize(n);
    partial.resize(half ? threads : 0);
    auto add_boundary = [&](Index i, ConcentrationGradient<Dim>& s) {
        if (!nb.near_walls[i]) return;
        nb.boundary_cells.for_each_candidate(f.x[i], [&](Index k) {
            const Vec<Dim> r_ij = f.x[i] - nb.boundary.x[k];
            const Real r2 = r_ij.squaredNorm();
            if (r2 < support2) s.add(kernel, r_ij, r2, nb.boundary.m[k] / nb.boundary.rho[k]);
        });
    };
#pragma omp parallel num_threads(threads)
    {
        if (half) {
            const int team = omp_get_num_threads();  // the arrays of the threads that ran, no stale ones
            std::vector<ConcentrationGradient<Dim>>& mine = partial[omp_get_thread_num()];
            mine.assign(n, ConcentrationGradient<Dim>{});
#pragma omp for schedule(static)
            for (Index i = 0; i < n; ++i) {
                const Real V_i = f.m[i] / f.rho[i];
                for (Index e = nb.row_start[i]; e < nb.row_start[i + 1]; ++e) {
                    const Index j = nb.neighbours[e];
                    const Vec<Dim> r_ij = f.x[i] - f.x[j];
                    const Real r2 = r_ij.squaredNorm();
                    if (r2 >= support2) continue;
                    const Vec<Dim> grad_W = ConcentrationGradient<Dim>::gradient(kernel, r_ij, r2);
                    mine[i].add(r_ij, grad_W, f.m[j] / f.rho[j]);
                    mine[j].add(-r_ij, -grad_W, V_i);  // the pair from j: r_ji = -r_ij, grad_j W_ji = -grad_i W_ij
                }
            }
#pragma omp for schedule(static)
            for (Index i = 0; i < n; ++i) {
                ConcentrationGradient<Dim> s;
                for (int t = 0; t < team; ++t) {
                    s.grad_C += partial[t][i].grad_C;
                    s.div_r += partial[t][i].div_r;
                }
                add_boundary(i, s);
                sums[i] = s;
            }
        } else {
#pragma omp for schedule(static)
            for (Index i = 0; i < n; ++i) {
                ConcentrationGradient<Dim> s;
                for (Index e = nb.row_start[i]; e < nb.row_start[i + 1]; ++e) {
                    const Index j = nb.neighbours[e];
                    const Vec<Dim> r_ij = f.x[i] - f.x[j];
                    const Real r2 = r_ij.squaredNorm();
                    if (r2 < support2) s.add(kernel, r_ij, r2, f.m[j] / f.rho[j]);
                }
                add_boundary(i, s);
                sums[i] = s;
            }
        }
    }
}

// The shift of a step: every particle's sums, then the shift, with the sums' scratch kept between steps.
template <int Dim>
struct ShiftingPass {
    ParticleShiftingLind2012 shifting;
    std::vector<ConcentrationGradient<Dim>> sums;
    std::vector<std::vector<ConcentrationGradient<Dim>>> partial;  // per thread, over half rows

    // Over the sources a search keeps them in.
    template <class Kernel>
    void apply(const Kernel& kernel, FluidParticles<Dim>& f, const FaceSources<Dim>& in, Real dt) {
        concentration_sums(kernel, f.x, in, sums);
        shifting.apply(f, sums, 0.5 * kernel.support_radius(), dt);
    }

    // Over Verlet lists (half: rows of j > i only).
    template <class Kernel>
    void apply(const Kernel& kernel, FluidParticles<Dim>& f, const ListedNeighbourhood<Dim>& nb, bool half, Real dt) {
        concentration_sums(kernel, nb, f.size(), half, sums, partial);
        shifting.apply(f, sums, 0.5 * kernel.support_radius(), dt);
    }
};

}  // namespace surge
