// SPDX-License-Identifier: BSD-3-Clause
// Fickian particle shifting (Lind, Xu, Stansby & Rogers 2012, J. Comput. Phys. 231:1499) with the
// diffusion coefficient D = A h |v_i| dt of Skillen et al. 2013 (Comput. Methods Appl. Mech. Engrg.
// 265:163) and the free-surface ramp of DualSPHysics (Crespo et al. 2015, Comput. Phys. Commun.
// 187:204), a scene option ([shifting] model = "lind_2012"):
//
//   delta r_i = -A h |v_i| dt f_i grad C_i,    grad C_i = sum_j V_j grad_i W_ij,    V_j = m_j / rho_j
//   div r_i   = -sum_j V_j r_ij . grad_i W_ij  (d in the bulk, less where the free surface cuts the support)
//   f_i = 0 for div r_i <= t,  (div r_i - t) / (d - t) above it, at most 1   (t: the free-surface threshold)
//   |delta r_i| <= max_shift                   (0.1 dx: DualSPHysics' recommended bound)
//
// over every source j within 2h: fluid, ghosts and wall dummies, which complete the support at a wall,
// so a particle is not drawn into it. Why: under tension particles pair and clump, which the pressure
// gradient does not undo (the modern preset's 1 mm run, stability/README.md); shifting moves each
// particle down its concentration gradient, towards an even spacing. At the free surface grad C points
// into the water and would pull the surface particles out of it: the ramp switches the shift off there.
// |v_i| leaves still water still. Velocity and density are kept as they are (no Taylor correction of
// them, as in DualSPHysics' weakly compressible scheme): the shift is bounded to a tenth of dx a step.
//
// Applied at the start of a step, to the state whose rates and sources are fresh (solver/simulation.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "particles/fluid_particles.hpp"

namespace surge {

// grad C_i and div r_i, summed over i's sources.
template <int Dim>
struct ConcentrationGradient {
    Vec<Dim> grad_C = Vec<Dim>::Zero();  // [1/m]
    Real div_r = 0;                      // [-]

    // Source j at r_ij = x_i - x_j, grad_W = grad_i W_ij, with volume V_j [m^Dim].
    SURGE_HD void add(const Vec<Dim>& r_ij, const Vec<Dim>& grad_W, Real V_j) {
        grad_C += V_j * grad_W;
        div_r -= V_j * r_ij.dot(grad_W);
    }

    // The same from r2 = |r_ij|^2 within the support.
    template <class Kernel>
    SURGE_HD void add(const Kernel& kernel, const Vec<Dim>& r_ij, Real r2, Real V_j) {
        add(r_ij, gradient(kernel, r_ij, r2), V_j);
    }

    template <class Kernel>
    SURGE_HD static Vec<Dim> gradient(const Kernel& kernel, const Vec<Dim>& r_ij, Real r2) {
        const Real r = std::sqrt(r2);
        if (!(r > 0)) return Vec<Dim>::Zero();  // i itself
        return (kernel.dW_dr(r) / r) * r_ij;
    }
};

struct ParticleShiftingLind2012 {
    Real coefficient;  // A [-]
    Real threshold;    // t: div r at and below which a particle counts as on the free surface [-]
    Real max_shift;    // [m]

    // delta r_i from i's sums, its speed |v_i| [m/s], the smoothing length h [m] and the step dt [s].
    template <int Dim>
    SURGE_HD Vec<Dim> shift(const ConcentrationGradient<Dim>& s, Real speed, Real h, Real dt) const {
        const Real ramp = std::clamp((s.div_r - threshold) / (Dim - threshold), Real(0), Real(1));
        const Vec<Dim> dr = (-coefficient * h * speed * dt * ramp) * s.grad_C;
        const Real length = dr.norm();
        return length > max_shift ? Vec<Dim>((max_shift / length) * dr) : dr;
    }

    // Every fluid particle of f shifted by its sums (computed before any particle moves:
    // solver/concentration_sums.hpp).
    template <int Dim>
    void apply(FluidParticles<Dim>& f, const std::vector<ConcentrationGradient<Dim>>& sums, Real h, Real dt) const {
        const Index n = f.size();
#pragma omp parallel for schedule(static)
        for (Index i = 0; i < n; ++i) f.x[i] += shift(sums[i], f.v[i].norm(), h, dt);
    }
};

}  // namespace surge
