// SPDX-License-Identifier: BSD-3-Clause
// The guard's per-step predicate (ParticleGuard::flagged and the blocked count_flagged, written without
// branches) against the functions that name what it found (where_is, out_of_band, too_fast), on points all around
// a tank and an obstacle, on the tolerances' edges, and on NaN, infinite and huge coordinates and densities.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "solver/escape_check.hpp"

namespace surge {
namespace {

template <int Dim>
Box<Dim> box(double lo, double hi) {
    Box<Dim> b;
    b.lo = Vec<Dim>::Constant(lo);
    b.hi = Vec<Dim>::Constant(hi);
    return b;
}

// Values on both sides of every plane of the tank, the obstacle, the tolerances and the ceiling, and
// the ones no comparison orders or whose sum overflows.
std::vector<double> coordinates(const EscapeParams& e, std::mt19937& rng) {
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> c = {std::nan(""), inf, -inf, 1e308, -1e308, 0.0, 1.0, e.ceiling};
    for (double plane : {0.0, 1.0, 0.4, 0.6, e.ceiling})
        for (double d : {-e.tolerance, 0.0, e.tolerance}) {
            c.push_back(plane + d);
            c.push_back(std::nextafter(plane + d, inf));
            c.push_back(std::nextafter(plane + d, -inf));
        }
    std::uniform_real_distribution<double> u(-0.2, 1.6);
    for (int k = 0; k < 20; ++k) c.push_back(u(rng));
    return c;
}

template <int Dim>
void expect_flagged_is_where_is(bool open_top, int obstacles) {
    SCOPED_TRACE(::testing::Message() << Dim << "D, " << (open_top ? "open" : "closed") << ", " << obstacles << " obstacles");
    const Box<Dim> tank = box<Dim>(0.0, 1.0);
    const std::vector<Box<Dim>> inside = {box<Dim>(0.4, 0.6), box<Dim>(0.1, 0.3)};
    const EscapeParams escape{0.01, open_top, 1.3};
    const ParticleGuard<Dim> g{tank, escape, inside.data(), obstacles, 1000.0, 0.5, 10.0};
    std::mt19937 rng(7);
    const std::vector<double> c = coordinates(escape, rng);
    const std::vector<double> rho = {1000.0, 499.9, 500.0, 1500.0, 1500.1, std::nan(""), -1.0};
    // speeds about max_speed = 10 m/s, each in a random direction: |v| = 10 is not too fast
    const std::vector<double> speed = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 3.0, 3.0, 9.999, 10.0, 10.001, 1e3, 1e300};
    std::uniform_int_distribution<std::size_t> pick(0, c.size() - 1), pick_rho(0, rho.size() - 1),
        pick_speed(0, speed.size() - 1);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    FluidParticles<Dim> f;
    long expected_count = 0;
    for (int k = 0; k < 30011; ++k) {  // not a whole number of count_flagged's blocks
        Vec<Dim> x;
        for (int a = 0; a < Dim; ++a) x[a] = c[pick(rng)];
        const double r = rho[pick_rho(rng)];
        Vec<Dim> v = Vec<Dim>::Zero();
        v[0] = speed[pick_speed(rng)];
        if (v[0] > 0 && v[0] < 1e300) {  // a random direction, |v| kept to round-off except on the edge
            Vec<Dim> e;
            for (int a = 0; a < Dim; ++a) e[a] = unit(rng);
            if (v[0] != 10.0 && e.norm() > 0.1) v = v[0] * e / e.norm();
        }
        const bool fast = v.norm() > 10.0;
        ASSERT_EQ(g.too_fast(v), fast) << "v = (" << v.transpose() << ")";
        const bool expected = g.out_of_band(r) || fast || g.where_is(x) != Whereabouts::inside;
        ASSERT_EQ(g.flagged(x, v, r), expected) << "x = (" << x.transpose() << "), v = (" << v.transpose() << "), rho = " << r;
        f.push_back(x, r, 1.0);
        f.v.back() = v;
        expected_count += expected;
    }
    EXPECT_EQ(count_flagged(g, f), expected_count);
    // Both answers were asked for many times.
    EXPECT_GT(expected_count, f.size() / 10);
    EXPECT_LT(expected_count, f.size() - f.size() / 10);
}

TEST(GuardPredicate, FlaggedIsWhereIsTheDensityBandAndTheSpeed) {
    for (int obstacles : {0, 1, 2}) {
        expect_flagged_is_where_is<2>(true, obstacles);
        expect_flagged_is_where_is<2>(false, obstacles);
        expect_flagged_is_where_is<3>(true, obstacles);
        expect_flagged_is_where_is<3>(false, obstacles);
    }
}

}  // namespace
}  // namespace surge
