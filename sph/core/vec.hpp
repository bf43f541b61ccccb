// SPDX-License-Identifier: BSD-3-Clause
// Small fixed-size vectors (Eigen) used for positions, velocities and accelerations.
#pragma once

#include <Eigen/Core>

namespace surge {

using Real = double;

template <int Dim>
using Vec = Eigen::Matrix<Real, Dim, 1>;

template <int Dim>
inline Vec<Dim> zero_vec() {
    return Vec<Dim>::Zero();
}

}  // namespace surge
