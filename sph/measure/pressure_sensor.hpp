// SPDX-License-Identifier: BSD-3-Clause
// Wall pressure sensor: the Shepard-interpolated pressure at a point moved off the wall into the fluid.
//
//   p_sensor = <p>(x_w + d n) + rho0 g d n_z,   d = h,   when the point is wet (S >= 0.5), else 0 (air)
//
// Why d = h: on the wall itself half the kernel lies in the solid and the fluid sum is biased; a point
// one smoothing length off sees mostly fluid while staying inside the impact's pressure peak (probe
// placement as discussed for DualSPHysics' MeasureTool). The hydrostatic term refers the reading back to
// the wall point when the normal has a vertical part (zero for the side-wall sensors of the scenes).
#pragma once

#include "measure/point_interpolation.hpp"
#include "scene/scene.hpp"

namespace surge {

template <int Dim>
struct PressureSensor {
    Vec<Dim> x_s;           // x_w + d n [m]
    double hydrostatic;     // rho0 g d n_z [Pa]

    static PressureSensor at(const PressureSensorSpec& spec, double offset, double rho0, double g) {
        PressureSensor s;
        for (int a = 0; a < Dim; ++a) s.x_s[a] = spec.point[a] + offset * spec.normal[a];
        s.hydrostatic = rho0 * g * offset * spec.normal[Dim - 1];
        return s;
    }

    template <class Kernel>
    double read(const Kernel& kernel, const FluidParticles<Dim>& f, const CellList<Dim>& cells) const {
        const PointSample<Dim> s = sample_point(kernel, f, cells, x_s);
        return s.wet() ? s.pressure + hydrostatic : 0.0;
    }
};

}  // namespace surge
