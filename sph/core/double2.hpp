// SPDX-License-Identifier: BSD-3-Clause
// Two doubles side by side, as one arithmetic type T of the pair terms (core/arithmetic.hpp): a pass that
// evaluates each fluid pair once puts i's side of the pair in lane 0 and j's in lane 1
// (solver/pair_both_sides.hpp), so that one SIMD instruction does both sides' operation.
//
// Every operation is IEEE double arithmetic lane by lane, in the order the term's expression gives it, and
// the build does not fuse a*b + c (-ffp-contract=off): each lane computes bit for bit what the term in
// Real computes for that side. Under nvcc, which reads these headers too (the device refuses pairs once,
// so no kernel uses them), the lanes are two plain doubles with the same operations rather than GCC's
// vector type.
#pragma once

#include "core/device.hpp"

namespace surge {

#if defined(__CUDACC__)
struct Double2 {
    double l[2];
    Double2() = default;
    SURGE_HD Double2(double a) : l{a, a} {}  // implicit: a constant of a term, in both lanes
    SURGE_HD Double2(double a, double b) : l{a, b} {}
    SURGE_HD double lane(int k) const { return l[k]; }
    SURGE_HD friend Double2 operator+(const Double2& x, const Double2& y) { return {x.l[0] + y.l[0], x.l[1] + y.l[1]}; }
    SURGE_HD friend Double2 operator-(const Double2& x, const Double2& y) { return {x.l[0] - y.l[0], x.l[1] - y.l[1]}; }
    SURGE_HD friend Double2 operator*(const Double2& x, const Double2& y) { return {x.l[0] * y.l[0], x.l[1] * y.l[1]}; }
    SURGE_HD friend Double2 operator/(const Double2& x, const Double2& y) { return {x.l[0] / y.l[0], x.l[1] / y.l[1]}; }
    SURGE_HD friend Double2 operator-(const Double2& x) { return {-x.l[0], -x.l[1]}; }
};

struct Mask2 {
    bool l[2];
};

SURGE_HD Mask2 operator<(const Double2& x, const Double2& y) { return {{x.l[0] < y.l[0], x.l[1] < y.l[1]}}; }
SURGE_HD Double2 select(const Mask2& c, const Double2& a, const Double2& b) {
    return {c.l[0] ? a.l[0] : b.l[0], c.l[1] ? a.l[1] : b.l[1]};
}
#else
struct Double2 {
    using V = double __attribute__((vector_size(16)));
    V v;
    Double2() = default;
    Double2(double a) : v{a, a} {}  // implicit: a constant of a term, in both lanes
    Double2(double a, double b) : v{a, b} {}
    double lane(int k) const { return v[k]; }
    friend Double2 operator+(const Double2& x, const Double2& y) { return of(x.v + y.v); }
    friend Double2 operator-(const Double2& x, const Double2& y) { return of(x.v - y.v); }
    friend Double2 operator*(const Double2& x, const Double2& y) { return of(x.v * y.v); }
    friend Double2 operator/(const Double2& x, const Double2& y) { return of(x.v / y.v); }
    friend Double2 operator-(const Double2& x) { return of(-x.v); }

private:
    static Double2 of(V v) {
        Double2 d;
        d.v = v;
        return d;
    }
};

// Lane k true: all bits set (GCC's vector comparison).
struct Mask2 {
    using M = long __attribute__((vector_size(16)));
    M m;
};

inline Mask2 operator<(const Double2& x, const Double2& y) { return {x.v < y.v}; }
inline Double2 select(const Mask2& c, const Double2& a, const Double2& b) {
    Double2 d;
    d.v = c.m ? a.v : b.v;  // lane by lane
    return d;
}
#endif

SURGE_HD Double2& operator+=(Double2& x, const Double2& y) { return x = x + y; }
SURGE_HD Double2& operator-=(Double2& x, const Double2& y) { return x = x - y; }

}  // namespace surge
