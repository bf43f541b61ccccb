// SPDX-License-Identifier: BSD-3-Clause
// Wall pressure sensor: the Shepard-interpolated pressure at a point moved off the wall into the fluid.
//
//   p_sensor = <p>(x_w + d n) + rho0 g d n_z,   d = h,   when the point is wet (S >= 0.5), else 0 (air)
//
// With walls that carry the fluid pressure (Adami et al. 2012 dummies) the sensor sits on the face
// itself, d = 0: p_sensor = sum_j V_j p_j W / sum_j V_j W over fluid and dummies, the dummies standing
// in for the half of the support that lies in the solid; wet when the fluid's own kernel sum is at
// least half the interior threshold (half the support is solid).
//
// Why d = h: on the wall itself half the kernel lies in the solid and the fluid sum is biased; a point
// one smoothing length off sees mostly fluid while staying inside the impact's pressure peak (probe
// placement as discussed for DualSPHysics' MeasureTool). The hydrostatic term refers the reading back to
// the wall point when the normal has a vertical part (zero for the side-wall sensors of the scenes).
#pragma once

#include "measure/point_interpolation.hpp"
#include "solver/neighbourhood.hpp"
#include "scene/scene.hpp"

namespace surge {

template <int Dim>
struct PressureSensor {
    Vec<Dim> x_s;           // x_w + d n [m]
    double hydrostatic;     // rho0 g d n_z [Pa]
    bool on_face = false;   // d = 0, read over fluid and wall dummies
    int wall_force = -1;    // >= 0: read instead by the plan's wall_force sensor of that index (measure/sample_plan.hpp)

    static PressureSensor at(const PressureSensorSpec& spec, double offset, double rho0, double g) {
        PressureSensor s;
        s.on_face = offset == 0.0;
        for (int a = 0; a < Dim; ++a) s.x_s[a] = spec.point[a] + offset * spec.normal[a];
        s.hydrostatic = rho0 * g * offset * spec.normal[Dim - 1];
        return s;
    }

    template <class Kernel>
    SURGE_HD double read(const Kernel& kernel, const FluidView<Dim>& f) const {
        const PointSample<Dim> s = sample_point(kernel, f, x_s);
        return s.wet() ? s.pressure + hydrostatic : 0.0;
    }

    // The sums an on-face reading takes: over the fluid (body < 0) and over fluid, dummies and ghosts.
    struct FaceSums {
        double S_fluid = 0, S = 0, sum_p = 0;
    };

    // Adds the sources of src within reach (their cell list: cells) to s.
    template <class Kernel>
    SURGE_HD void add_on_face(const Kernel& kernel, const SourceView<Dim>& src, const CellRanges<Dim>& cells, FaceSums& s) const {
        using std::sqrt;
        const double reach2 = kernel.support_radius() * kernel.support_radius();
        cells.for_each_candidate(x_s, [&](Index j) {
            const double r2 = (x_s - src.x[j]).squaredNorm();
            if (r2 >= reach2) return;
            const double VW = src.m[j] / src.rho[j] * kernel.W(sqrt(r2));
            if (src.body[j] < 0) s.S_fluid += VW;
            s.S += VW;
            s.sum_p += VW * src.p[j];
        });
    }

    SURGE_HD double face_reading(const FaceSums& s) const {
        return s.S_fluid >= 0.5 * wet_threshold && s.S > 0 ? s.sum_p / s.S : 0.0;
    }

    // On the face, from a source block of fluid and dummies (no ghosts in such a run).
    template <class Kernel>
    SURGE_HD double read_on_face(const Kernel& kernel, const SourceView<Dim>& src, const CellRanges<Dim>& cells) const {
        FaceSums s;
        add_on_face(kernel, src, cells, s);
        return face_reading(s);
    }

    // The same from the views a search keeps the sources in, one after the other.
    template <class Kernel>
    double read_on_face(const Kernel& kernel, const FaceSources<Dim>& in) const {
        FaceSums s;
        for (int k = 0; k < in.parts; ++k) add_on_face(kernel, in.src[k], in.cells[k], s);
        return face_reading(s);
    }
};

}  // namespace surge
