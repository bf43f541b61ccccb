// SPDX-License-Identifier: BSD-3-Clause
// Velocity probe: one component of the Shepard-interpolated velocity at a point, nan when dry (S < 0.5).
#pragma once

#include <limits>

#include "measure/point_interpolation.hpp"

namespace surge {

template <int Dim>
struct VelocityProbe {
    Vec<Dim> point;  // [m]
    int component;

    template <class Kernel>
    SURGE_HD double read(const Kernel& kernel, const FluidView<Dim>& f) const {
        const PointSample<Dim> s = sample_point(kernel, f, point);
        return s.wet() ? s.velocity[component] : std::numeric_limits<double>::quiet_NaN();
    }
};

}  // namespace surge
