// SPDX-License-Identifier: BSD-3-Clause
// Wall pressure as the wall's load: the fluid's force on the face per area around the sensor point (a
// scene option: [[measurements.pressure]] reading = "wall_force").
//
//   p_s = -n . sum_i w(t_i - t_s) F_i / D,    D = integral of w(t - t_s) over the face,
//   w(t) = prod_b W1(t_b, h)   over the face's tangential axes b (one in 2D, two in 3D)
//
// F_i = -m_i sum_j a_ij is fluid particle i's force on the body (measure/body_force.hpp: its pairs with
// the body's ghosts or dummies and wall particles), over the fluid within the support in front of the
// face and on its extent; W1 is the 1D cubic B-spline of the run's smoothing length h (support 2h,
// unit integral). In 2D F_i is per metre of span and w is per metre: p is in Pa either way. Near a
// face's edge D < 1: the reading is the mean load over the part of the footprint on the face.
//
// Why: the kernel reading (measure/pressure_sensor.hpp) interpolates the fluid's pressure at the face,
// which the wall's momentum exchange need not follow: over the obstacle's face of the default dam break
// its readings add up to 10-17 % more than the obstacle's force during the impact at 2 mm, and 15-31 %
// more with particle shifting, while that force agrees with interFoam's (bench/README.md). Smooth
// weights, not a patch with sharp edges: a patch holds a whole number of particle rows, so its reading
// jumps by a row's share as its edges cross them.
#pragma once

#include <algorithm>
#include <cmath>

#include "kernels/cubic_spline.hpp"
#include "measure/body_force.hpp"
#include "scene/sensor_face.hpp"

namespace surge {

// Particle i's share of the sensor's load: w(t_i - t_s) F_i.
template <int Dim>
struct FaceWeight {
    int axis;        // of the normal
    Vec<Dim> point;  // [m] the sensor's point
    CubicSpline<1> W1;

    SURGE_HD Vec<Dim> operator()(const Vec<Dim>& x_i, const Vec<Dim>& F_i) const {
        Real w = 1;
        for (int b = 0; b < Dim; ++b)
            if (b != axis) w *= W1.W(std::abs(x_i[b] - point[b]));
        return w * F_i;
    }
};

template <int Dim>
struct WallForceSensor {
    BodyForce<Dim> force;   // of the face's body, over the fluid in front of the face within the footprint
    FaceWeight<Dim> weight;
    Real sign;              // n = sign e_axis
    Real D;                 // [-] the weight's integral over the face

    // For a sensor at `point` on `face`, with the smoothing length h and the kernel's support radius [m].
    static WallForceSensor at(const Vec<Dim>& point, const SensorFace& face, Real h, Real support) {
        WallForceSensor s{{}, {face.axis, point, CubicSpline<1>(h)}, face.sign, 1};
        Box<Dim> reach;
        for (int b = 0; b < Dim; ++b) {
            if (b == face.axis) continue;
            reach.lo[b] = std::max<Real>(face.lo[b], point[b] - 2 * h);
            reach.hi[b] = std::min<Real>(face.hi[b], point[b] + 2 * h);
            s.D *= integral(s.weight.W1, reach.lo[b] - point[b], reach.hi[b] - point[b]);
        }
        // In front of the face only: fluid behind its plane (beyond a thin body) pushes on another face.
        const Real plane = point[face.axis];
        reach.lo[face.axis] = face.sign > 0 ? plane : plane - support;
        reach.hi[face.axis] = face.sign > 0 ? plane + support : plane;
        s.force = BodyForce<Dim>{face.body, reach};
        return s;
    }

    // The integral of W1(|t|) over [a, b] (composite Simpson, once per sensor).
    static Real integral(const CubicSpline<1>& W1, Real a, Real b) {
        constexpr int n = 4096;
        const Real dt = (b - a) / n;
        Real sum = W1.W(std::abs(a)) + W1.W(std::abs(b));
        for (int k = 1; k < n; ++k) sum += (k % 2 ? 4 : 2) * W1.W(std::abs(a + k * dt));
        return sum * dt / 3;
    }

    // (+ 0: a dry sensor, F = 0, writes 0 rather than -0.)
    SURGE_HD Real pressure(const Vec<Dim>& F) const { return -sign * F[weight.axis] / D + Real(0); }

    // From a refreshed host simulation, as BodyForce::read.
    template <class Sim>
    double read(const Sim& sim) const {
        return pressure(force.read(sim, weight));
    }
};

}  // namespace surge
