// SPDX-License-Identifier: BSD-3-Clause
// Wendland C2 kernel (Wendland 1995; SPH use: Dehnen & Aly 2012), a scene option against pairing.
//
//   W(r, h) = alpha_d (1 - q/2)^4 (2q + 1)   0 <= q <= 2,   q = r / h
//   alpha_d = 7 / (4 pi h^2) in 2D,  21 / (16 pi h^3) in 3D.   Support radius 2h.
#pragma once

#include <numbers>
#include <type_traits>

#include "core/device.hpp"
#include "core/arithmetic.hpp"
#include "core/vec.hpp"

namespace surge {

template <int Dim>
struct WendlandC2 {
    static constexpr const char* name = "wendland_c2";
    Real h;
    Real inv_h;
    Real alpha_d;

    explicit WendlandC2(Real smoothing_length)
        : h(smoothing_length), inv_h(1.0 / smoothing_length), alpha_d(normalisation(smoothing_length)) {}

    static Real normalisation(Real h) {
        if constexpr (Dim == 2) return 7.0 / (4.0 * std::numbers::pi * h * h);
        else return 21.0 / (16.0 * std::numbers::pi * h * h * h);
    }

    SURGE_HD Real support_radius() const { return 2.0 * h; }

    // T: Real, or float / double in a device kernel (core/arithmetic.hpp).
    template <Arithmetic T, class How = Branching>
    SURGE_HD T W(T r, How = {}) const {
        const T q = r * inv_h;
        return within<How>(q, [&] {
            const T s = 1.0 - 0.5 * q;
            return alpha_d * s * s * s * s * (2.0 * q + 1.0);
        });
    }

    template <Arithmetic T, class How = Branching>
    SURGE_HD T dW_dr(T r, How = {}) const {
        const T q = r * inv_h;
        return within<How>(q, [&] {
            const T s = 1.0 - 0.5 * q;
            return -5.0 * alpha_d * inv_h * q * s * s * s;
        });
    }

private:
    // inside() for q < 2, 0 beyond (How: core/arithmetic.hpp).
    template <class How, Arithmetic T, class Inside>
    SURGE_HD static T within(T q, Inside inside) {
        if constexpr (std::is_same_v<How, BranchFree>) {
            const T a = inside();
            return select(q >= 2.0, T(0), a);
        } else {
            if (q >= 2.0) return T(0);
            return inside();
        }
    }
};

}  // namespace surge
