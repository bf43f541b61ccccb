// SPDX-License-Identifier: BSD-3-Clause
// The kernel at a pair's distance r = sqrt(r2):
//
//   grad_over_r = (dW/dr)(r) / r     (0 for the self pair, r = 0),  so grad_i W_ij = grad_over_r r_ij
//   W           = W(r)               where a term needs it (Physics::needs_W), else 0
//
// How: by the kernel's branches, or each piece evaluated and one selected (the same values; a loop of
// them vectorises: solver/pair_run.hpp).
#pragma once

#include <cmath>

#include "core/arithmetic.hpp"
#include "core/device.hpp"

namespace surge {

template <class T>
struct KernelAt {
    T grad_over_r;
    T W;
};

template <class How = Branching, class PhysicsT, class T>
SURGE_HD KernelAt<T> kernel_at(const PhysicsT& phys, T r2) {
    using std::sqrt;
    const T r = sqrt(r2);
    // The self pair (r = 0) has a zero gradient; dividing by r there would give NaN.
    return {select(r > 0.0, T(phys.kernel.dW_dr(r, How{}) / r), T(0.0)), PhysicsT::needs_W ? phys.kernel.W(r, How{}) : T(0.0)};
}

}  // namespace surge
