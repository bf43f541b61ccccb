// SPDX-License-Identifier: BSD-3-Clause
// Water-height gauge: the kernel-smoothed thickness of water on the vertical line through the gauge,
// the SPH analogue of VOF's integral of alpha along the line:
//
//   H(x_g) = integral over z of S(x_g, z) dz,   S = sum_j V_j W(x - x_j)
//
// Integrated from 2h below the floor, so particles next to the floor count their whole kernel, to the
// tank top, with the midpoint rule at dz = h/4 (the cubic spline is resolved to well under 1%).
#pragma once

#include "measure/point_interpolation.hpp"

namespace surge {

template <int Dim>
struct WaterGauge {
    Vec<Dim> base;   // the gauge's horizontal position, vertical coordinate = floor [m]
    double top;      // [m] upper end of the integration

    // The midpoint rule's step [m].
    template <class Kernel>
    SURGE_HD double step(const Kernel& kernel) const { return 0.25 * kernel.h; }

    // Calls at(x) for each point of the integration, bottom to top: what read() sums, and the points a
    // host reader spreads over its threads (measure/gauge_reader.hpp).
    template <class Kernel, class At>
    SURGE_HD void for_each_point(const Kernel& kernel, At&& at) const {
        const double dz = step(kernel);
        const double start = base[Dim - 1] - kernel.support_radius();
        Vec<Dim> x = base;
        for (double z = start + 0.5 * dz; z < top; z += dz) {
            x[Dim - 1] = z;
            at(x);
        }
    }

    template <class Kernel>
    SURGE_HD double read(const Kernel& kernel, const FluidView<Dim>& f) const {
        const double dz = step(kernel);
        double H = 0;
        for_each_point(kernel, [&](const Vec<Dim>& x) { H += sample_point(kernel, f, x).kernel_sum * dz; });
        return H;
    }
};

}  // namespace surge
