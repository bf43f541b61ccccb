// SPDX-License-Identifier: BSD-3-Clause
// Water-height gauge: the kernel-smoothed thickness of water on the vertical line through the gauge,
// the SPH analogue of VOF's integral of alpha along the line:
//
//   H(x_g) = integral over z of S(x_g, z) dz,   S = sum_j V_j W(x - x_j)
//
// Integrated from 2h below the floor, so particles next to the floor count their whole kernel, to the
// tank top, with the midpoint rule at dz = h/4 (the cubic spline is resolved to well under 1%).
#pragma once

#include <vector>

#include "measure/point_interpolation.hpp"

namespace surge {

template <int Dim>
struct WaterGauge {
    Vec<Dim> base;   // the gauge's horizontal position, vertical coordinate = floor [m]
    double top;      // [m] upper end of the integration

    template <class Kernel>
    SURGE_HD double read(const Kernel& kernel, const FluidView<Dim>& f) const {
        return integrate(kernel, [&](const Vec<Dim>& x) { return sample_point(kernel, f, x).kernel_sum; });
    }

    // H from S at the column's points, bottom to top: sum_at(x) gives S(x). read() evaluates S on the way;
    // the host evaluates the points' S in parallel first (read_in_parallel()), then sums them here in the
    // same order, so the same bits.
    template <class Kernel, class SumAt>
    SURGE_HD double integrate(const Kernel& kernel, SumAt&& sum_at) const {
        const double dz = 0.25 * kernel.h;
        const double start = base[Dim - 1] - kernel.support_radius();
        double H = 0;
        Vec<Dim> x = base;
        for (double z = start + 0.5 * dz; z < top; z += dz) {
            x[Dim - 1] = z;
            H += sum_at(x) * dz;
        }
        return H;
    }
};

// WaterGauge::read() with the column's points shared among the threads (a gauge samples some thousand
// points a step); each point's S is one thread's, and they are summed in order: read()'s bits.
// points: scratch for the point positions and their S.
template <int Dim, class Kernel>
double read_in_parallel(const WaterGauge<Dim>& g, const Kernel& kernel, const FluidView<Dim>& f,
                        std::vector<Vec<Dim>>& points, std::vector<double>& sums) {
    points.clear();
    g.integrate(kernel, [&](const Vec<Dim>& x) {
        points.push_back(x);
        return 0.0;
    });
    const Index n = static_cast<Index>(points.size());
    sums.resize(n);
#pragma omp parallel for schedule(static)
    for (Index k = 0; k < n; ++k) sums[k] = sample_point(kernel, f, points[k]).kernel_sum;
    Index k = 0;
    return g.integrate(kernel, [&](const Vec<Dim>&) { return sums[k++]; });
}

}  // namespace surge
