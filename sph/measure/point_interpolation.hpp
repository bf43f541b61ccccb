// SPDX-License-Identifier: BSD-3-Clause
// Kernel interpolation of the fluid at a point x_s (Shepard 1968 normalisation):
//
//   S(x_s) = sum_j V_j W(x_s - x_j),   V_j = m_j / rho_j        (~1 inside the fluid, ~0.5 at its surface)
//   <f>(x_s) = sum_j V_j f_j W(x_s - x_j) / S(x_s)
//
// A point counts as wet when S >= 0.5, the SPH analogue of the VOF isovalue alpha = 0.5.
#pragma once

#include <cmath>

#include "measure/fluid_view.hpp"

namespace surge {

inline constexpr double wet_threshold = 0.5;

template <int Dim>
struct PointSample {
    double kernel_sum = 0;       // S [-]
    double pressure = 0;         // <p> [Pa]
    Vec<Dim> velocity = Vec<Dim>::Zero();  // <v> [m/s]
    SURGE_HD bool wet() const { return kernel_sum >= wet_threshold; }
};

template <class Kernel, int Dim>
SURGE_HD PointSample<Dim> sample_point(const Kernel& kernel, const FluidView<Dim>& f, const Vec<Dim>& x_s) {
    using std::sqrt;
    PointSample<Dim> s;
    const double reach2 = kernel.support_radius() * kernel.support_radius();
    double sum_p = 0;
    Vec<Dim> sum_v = Vec<Dim>::Zero();
    f.cells.for_each_candidate(x_s, [&](Index j) {
        const double r2 = (x_s - f.x[j]).squaredNorm();
        if (r2 >= reach2) return;
        const double VW = f.m[j] / f.rho[j] * kernel.W(sqrt(r2));
        s.kernel_sum += VW;
        sum_p += VW * f.p[j];
        sum_v += VW * f.v[j];
    });
    if (s.kernel_sum > 0) {
        s.pressure = sum_p / s.kernel_sum;
        s.velocity = sum_v / s.kernel_sum;
    }
    return s;
}

// `cells` indexes f directly (the fluid is kept in cell order).
template <class Kernel, int Dim>
PointSample<Dim> sample_point(const Kernel& kernel, const FluidParticles<Dim>& f, const CellList<Dim>& cells,
                              const Vec<Dim>& x_s) {
    return sample_point(kernel, view_of(f, cells), x_s);
}

}  // namespace surge
