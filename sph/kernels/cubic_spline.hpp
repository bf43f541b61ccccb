// SPDX-License-Identifier: BSD-3-Clause
// Cubic-spline kernel (Monaghan & Lattanzio 1985), the founding paper's kernel (Liu, Chang & An 2009).
//
//   W(r, h) = alpha_d (1 - 1.5 q^2 + 0.75 q^3)   0 <= q <= 1,   q = r / h
//           = alpha_d (2 - q)^3 / 4              1 <  q <= 2
//           = 0                                  q > 2
//   alpha_d = 10 / (7 pi h^2) in 2D,  1 / (pi h^3) in 3D.   Support radius 2h.
//   (2 / (3 h) in 1D: the weight along a face of the wall-force sensors, measure/wall_force_sensor.hpp.)
#pragma once

#include <numbers>
#include <type_traits>

#include "core/device.hpp"
#include "core/arithmetic.hpp"
#include "core/vec.hpp"

namespace surge {

template <int Dim>
struct CubicSpline {
    static constexpr const char* name = "cubic_spline";
    Real h;
    Real inv_h;
    Real alpha_d;

    explicit CubicSpline(Real smoothing_length)
        : h(smoothing_length), inv_h(1.0 / smoothing_length), alpha_d(normalisation(smoothing_length)) {}

    static Real normalisation(Real h) {
        if constexpr (Dim == 1) return 2.0 / (3.0 * h);
        else if constexpr (Dim == 2) return 10.0 / (7.0 * std::numbers::pi * h * h);
        else return 1.0 / (std::numbers::pi * h * h * h);
    }

    SURGE_HD Real support_radius() const { return 2.0 * h; }

    // T: Real, or float / double in a device kernel (core/arithmetic.hpp).
    template <Arithmetic T, class How = Branching>
    SURGE_HD T W(T r, How = {}) const {
        const T q = r * inv_h;
        auto inner = [&] { return alpha_d * (1.0 - 1.5 * q * q + 0.75 * q * q * q); };
        auto outer = [&] {
            const T s = 2.0 - q;
            return 0.25 * alpha_d * s * s * s;
        };
        return piecewise<How>(q, inner, outer);
    }

    template <Arithmetic T, class How = Branching>
    SURGE_HD T dW_dr(T r, How = {}) const {
        const T q = r * inv_h;
        auto inner = [&] { return alpha_d * inv_h * (-3.0 * q + 2.25 * q * q); };
        auto outer = [&] {
            const T s = 2.0 - q;
            return -0.75 * alpha_d * inv_h * s * s;
        };
        return piecewise<How>(q, inner, outer);
    }

private:
    // inner() for q <= 1, outer() for 1 < q <= 2, 0 beyond. W and dW/dr branch through this one helper,
    // so a pair's two kernel calls have the same branch tree, which the compiler can share: the pair
    // passes measured 3 % faster than with the branches written out in each (bench/README.md).
    // BranchFree (core/arithmetic.hpp): both pieces evaluated and one selected, the same value.
    template <class How, Arithmetic T, class Inner, class Outer>
    SURGE_HD static T piecewise(T q, Inner inner, Outer outer) {
        if constexpr (std::is_same_v<How, BranchFree>) {
            const T a = inner(), b = outer();
            return select(q <= 1.0, a, select(q <= 2.0, b, T(0)));
        } else {
            if (q <= 1.0) return inner();
            if (q <= 2.0) return outer();
            return T(0);
        }
    }
};

}  // namespace surge
