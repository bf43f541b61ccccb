// SPDX-License-Identifier: BSD-3-Clause
// The arithmetic a pair term is written in: T = Real (double) on the host, and float or double in a
// device kernel. A term is written once, in T, and compiled for each.
//
// VecOf<Dim, T> is the vector of a pair: Eigen's Vec<Dim> for Real, so the host's pair terms are the
// Eigen expressions they always were, value for value, and SmallVec<Dim, T> otherwise (usable in
// device code, where Eigen is not). select(c, a, b) is a conditional contribution without a branch.
#pragma once

#include <type_traits>

#include "core/device.hpp"
#include "core/vec.hpp"

namespace surge {

// What a kernel or pair term may be evaluated in (an integer argument would truncate: not allowed).
template <class T>
concept Arithmetic = std::is_floating_point_v<T>;

template <class T>
SURGE_HD T select(bool c, T a, T b) {
    return c ? a : b;
}

// How a piecewise function (a kernel) picks its piece: by a branch, or by evaluating every piece and
// selecting one, the same value without a branch, which a loop over many arguments can vectorise.
struct Branching {};
struct BranchFree {};

// A fixed-size vector of any arithmetic type, with the few operations the pair terms use, in Eigen's
// order of operations (three terms as (a0 + a1) + a2; tests/test_pair_arithmetic.cpp checks the bits).
template <int Dim, class T>
struct SmallVec {
    T c[Dim];

    SURGE_HD static SmallVec Zero() {
        SmallVec v;
        for (int a = 0; a < Dim; ++a) v.c[a] = T(0);
        return v;
    }
    SURGE_HD T& operator[](int a) { return c[a]; }
    SURGE_HD const T& operator[](int a) const { return c[a]; }

    SURGE_HD T dot(const SmallVec& o) const {
        if constexpr (Dim == 2) return c[0] * o.c[0] + c[1] * o.c[1];
        else return (c[0] * o.c[0] + c[1] * o.c[1]) + c[2] * o.c[2];
    }
    SURGE_HD T squaredNorm() const { return dot(*this); }

    SURGE_HD SmallVec& operator+=(const SmallVec& o) {
        for (int a = 0; a < Dim; ++a) c[a] += o.c[a];
        return *this;
    }
    SURGE_HD SmallVec& operator-=(const SmallVec& o) {
        for (int a = 0; a < Dim; ++a) c[a] -= o.c[a];
        return *this;
    }
    SURGE_HD friend SmallVec operator-(const SmallVec& l, const SmallVec& r) {
        SmallVec v;
        for (int a = 0; a < Dim; ++a) v.c[a] = l.c[a] - r.c[a];
        return v;
    }
    SURGE_HD friend SmallVec operator*(const T& s, const SmallVec& r) {
        SmallVec v;
        for (int a = 0; a < Dim; ++a) v.c[a] = s * r.c[a];
        return v;
    }
};

template <int Dim, class T>
using VecOf = std::conditional_t<std::is_same_v<T, Real>, Vec<Dim>, SmallVec<Dim, T>>;

// A host vector in arithmetic T (for Real, x itself).
template <class T, int Dim>
SURGE_HD VecOf<Dim, T> in_arithmetic(const Vec<Dim>& x) {
    if constexpr (std::is_same_v<T, Real>) {
        return x;
    } else {
        SmallVec<Dim, T> v;
        for (int a = 0; a < Dim; ++a) v.c[a] = T(x[a]);
        return v;
    }
}

}  // namespace surge
