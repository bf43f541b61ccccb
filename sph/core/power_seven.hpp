// SPDX-License-Identifier: BSD-3-Clause
// x^7 exactly as std::pow(x, 7.0) gives it, without its call where it can be told cheaply (the Tait law's
// gamma = 7, eos/tait.hpp).
//
//   x^7 = x^4 x^3 in double-double arithmetic (products split exactly by fused multiply-adds; relative
//   error below 2^-100), then s = fl(hi + lo) and the remainder t = exact - s, |t| <= ulp(s)/2.
//
// s is the correctly rounded x^7 unless the exact value lies within the double-double's error of a
// rounding midpoint. glibc's pow (the Arm algorithm: exp within 0.509 ULP plus the log's relative error
// 1.3 * 2^-68 times |7 ln x| <= 4.9 on [1/2, 2]) is then within 0.5092 ULP of the exact value, so it too
// is s whenever the exact value lies more than 0.0092 ULP from the midpoint. Where it lies within 0.02 ULP
// (2 % of arguments), or s is a power of two (the ULP below it is half the one above), or x is outside
// [1/2, 2], std::pow itself is called. On 4 * 10^7 random arguments in [1/2, 2] glibc's pow differed from s
// only within 0.0078 ULP of a midpoint (tests/test_tait.cpp checks the identity on the arguments a run
// sees). Without hardware fused multiply-adds, and on a device, whose pow is another, it is std::pow.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#include "core/device.hpp"

namespace surge {

struct PowerSeven {
    double s;    // x^7
    bool exact;  // s is std::pow(x, 7.0) to the bit
};

#if defined(__FMA__) && !defined(__CUDA_ARCH__)
namespace power_seven_detail {

struct DoubleDouble {
    double hi, lo;
};

inline DoubleDouble square(double x) {
    const double p = x * x;
    return {p, std::fma(x, x, -p)};
}

// (a.hi + a.lo)(b.hi + b.lo), the a.lo b.lo term (below 2^-104 relative) left out.
inline DoubleDouble times(DoubleDouble a, DoubleDouble b) {
    const double p = a.hi * b.hi;
    const double e = std::fma(a.hi, b.lo, std::fma(a.lo, b.hi, std::fma(a.hi, b.hi, -p)));
    const double hi = p + e;
    return {hi, e - (hi - p)};
}

inline std::uint64_t bits(double x) {
    std::uint64_t u;
    std::memcpy(&u, &x, sizeof u);
    return u;
}

inline double from_bits(std::uint64_t u) {
    double x;
    std::memcpy(&x, &u, sizeof x);
    return x;
}

// x^7 rounded to the nearest double, and how far the exact value lies from it: t, |t| <= ulp / 2.
struct RoundedPower {
    double s, t, ulp;
};

inline RoundedPower rounded_power_seven(double x) {
    const DoubleDouble x2 = square(x);
    const DoubleDouble x4 = times(x2, x2);
    const DoubleDouble x3 = times(x2, {x, 0.0});
    const DoubleDouble x7 = times(x4, x3);
    const double s = x7.hi + x7.lo;
    const double t = x7.lo - (s - x7.hi);  // exact: |x7.lo| <= ulp(x7.hi) / 2
    // s is in [2^-7, 2^7], a normal number: its ULP has the exponent 52 below s's and no mantissa.
    return {s, t, from_bits((bits(s) & 0x7ff0000000000000ull) - (52ull << 52))};
}

}  // namespace power_seven_detail

// s = x^7 where the test above proves it std::pow's value; exact = false where std::pow must be called.
// No branch: a loop of them vectorises (eos/tait.hpp's update_many). Outside [1/2, 2] s is not used.
inline PowerSeven try_power_seven(double x) {
    using namespace power_seven_detail;
    const RoundedPower r = rounded_power_seven(x);
    const bool power_of_two = (bits(r.s) & 0x000fffffffffffffull) == 0;
    return {r.s, (x >= 0.5 && x <= 2.0) && !power_of_two && !(std::fabs(r.t) > 0.48 * r.ulp)};
}

inline double power_seven(double x) {
    const PowerSeven q = try_power_seven(x);
    return q.exact ? q.s : std::pow(x, 7.0);
}
#else
SURGE_HD PowerSeven try_power_seven(double x) { return {std::pow(x, 7.0), true}; }
SURGE_HD double power_seven(double x) { return std::pow(x, 7.0); }
#endif

}  // namespace surge
