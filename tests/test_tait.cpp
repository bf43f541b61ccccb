// SPDX-License-Identifier: BSD-3-Clause
// Tait equation of state: round trip, hydrostatic density, free-surface rule and density floor.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "core/power_seven.hpp"
#include "eos/tait.hpp"

namespace surge {
namespace {

Tait water(double beta = 0.95, bool tension = true) { return Tait(TaitParams{1000.0, 24.0, 7.0, beta, tension}); }

TEST(Tait, PressureDensityRoundTrip) {
    const Tait eos = water(0.0);
    for (double rho : {960.0, 999.0, 1000.0, 1003.0, 1050.0}) EXPECT_NEAR(eos.density(eos.pressure(rho)), rho, 1e-9);
    EXPECT_DOUBLE_EQ(eos.B, 1000.0 * 24.0 * 24.0 / 7.0);
    EXPECT_DOUBLE_EQ(eos.pressure(1000.0), 0.0);
}

TEST(Tait, HydrostaticDensityGivesRhoGDepth) {
    const Tait eos = water();
    for (double depth : {0.01, 0.1, 0.3}) EXPECT_NEAR(eos.pressure(eos.hydrostatic_density(depth, 9.81)), 1000.0 * 9.81 * depth, 1e-6);
}

TEST(Tait, FreeSurfaceParticlesHaveZeroPressureAndTheDensityOfZeroPressure) {
    const Tait eos = water(0.95);
    EXPECT_TRUE(eos.is_free_surface(940.0));
    EXPECT_FALSE(eos.is_free_surface(960.0));
    EXPECT_EQ(eos.pressure(940.0), 0.0);
    EXPECT_LT(eos.pressure(960.0), 0.0);  // the paper's Tait tension between beta rho0 and rho0
    EXPECT_EQ(eos.free_surface_density(100.0), 1000.0);
    EXPECT_EQ(eos.tait_pressure(eos.free_surface_density(100.0)), 0.0);
    EXPECT_EQ(eos.free_surface_density(960.0), 960.0);
    EXPECT_EQ(eos.free_surface_density(1010.0), 1010.0);
}

TEST(Tait, ClippedTensionIsZeroBelowRho0) {
    const Tait eos = water(0.95, false);
    EXPECT_EQ(eos.pressure(960.0), 0.0);
    EXPECT_GT(eos.pressure(1001.0), 0.0);
}

// u(rho) is the work the pressure law stores: du/drho = p / rho^2 (central differences), u(rho0) = 0,
// u >= 0 on both sides of rho0, and nothing stored where the pressure is clipped or flagged to zero.
// The free-surface flag sets p = 0 below beta rho0. With the Tait tension kept (the paper's baseline)
// the law jumps there from about -0.3 B to 0; with the tension clipped (negative_pressure = "zero")
// it is continuous at the flag: the only monotone law with p(rho0) = 0 and the flag's p = 0 at beta rho0.
TEST(Tait, ClippedTensionIsContinuousAtTheFreeSurfaceFlag) {
    const Tait kept(TaitParams{1000, 24, 7, 0.95, true});
    const Tait clipped(TaitParams{1000, 24, 7, 0.95, false});
    const double flag = 0.95 * 1000, eps = 1e-9 * flag;
    EXPECT_NEAR(clipped.pressure(flag + eps) - clipped.pressure(flag - eps), 0.0, 1e-12);
    const double jump = kept.pressure(flag + eps) - kept.pressure(flag - eps);
    EXPECT_NEAR(jump, kept.B * (std::pow(0.95, 7) - 1), 1e-6 * kept.B) << "the control: the kept tension jumps";
    EXPECT_LT(jump, -0.3 * kept.B);
    for (double rho = 940; rho < 1010; rho += 0.5) EXPECT_LE(clipped.pressure(rho), clipped.pressure(rho + 0.5));
}

TEST(Tait, ElasticEnergyIsThePressureWork) {
    const Tait eos = water(0.95);
    EXPECT_EQ(eos.elastic_energy(1000.0), 0.0);
    for (double rho : {955.0, 980.0, 999.0, 1001.0, 1020.0, 1100.0, 1400.0}) {
        const double d = 1e-3;
        const double slope = (eos.elastic_energy(rho + d) - eos.elastic_energy(rho - d)) / (2 * d);
        EXPECT_NEAR(slope, eos.pressure(rho) / (rho * rho), 1e-6 * std::abs(eos.pressure(rho) / (rho * rho)) + 1e-9) << rho;
        EXPECT_GT(eos.elastic_energy(rho), 0.0) << rho;
    }
    EXPECT_DOUBLE_EQ(eos.elastic_energy(900.0), eos.elastic_energy(950.0));  // flagged: p = 0, no more work
    EXPECT_EQ(water(0.95, false).elastic_energy(980.0), 0.0);               // clipped tension stores nothing
}

// power_seven is std::pow(x, 7.0) to the bit: on random arguments over its whole range and over the
// densities a run sees, on arguments whose 7th power lies near a rounding midpoint (where pow's
// 0.509 ULP is not correct rounding and the fast path must step aside), and outside its range.
TEST(PowerSeven, IsPowToTheBit) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> wide(0.5, 2.0), dense(0.94, 1.1);
    long differ = 0;
    for (int k = 0; k < 2000000; ++k) {
        const double x = k % 2 ? wide(rng) : dense(rng);
        differ += power_seven(x) != std::pow(x, 7.0);
    }
    EXPECT_EQ(differ, 0);
    const double inf = std::numeric_limits<double>::infinity();
    for (double x : {0.5, 1.0, 2.0, 0.95, 0.4999, 2.0001, 0.0, -0.0, -1.0, 3.0, 1e-300, inf, -inf})
        EXPECT_EQ(power_seven(x), std::pow(x, 7.0)) << x;
    EXPECT_TRUE(std::isnan(power_seven(std::numeric_limits<double>::quiet_NaN())));
}

#if defined(__FMA__)
TEST(PowerSeven, NearMidpointsItIsPowWhereTheRoundingAloneIsNot) {
    // Arguments whose exact 7th power lies within 0.03 ULP of a midpoint, told by the double-double.
    std::mt19937_64 rng(70);
    std::uniform_real_distribution<double> u(0.5, 2.0);
    long near = 0, rounding_differs = 0, differ = 0;
    while (near < 20000) {
        const double x = u(rng);
        const power_seven_detail::RoundedPower r = power_seven_detail::rounded_power_seven(x);
        if (std::fabs(r.t) < 0.47 * r.ulp) continue;
        ++near;
        rounding_differs += r.s != std::pow(x, 7.0);
        differ += power_seven(x) != std::pow(x, 7.0);
    }
    EXPECT_EQ(differ, 0);
    EXPECT_GT(rounding_differs, 0) << "the control: pow is not the correct rounding everywhere, so the fallback matters";
}
#endif

TEST(Tait, PressureIsTheTaitLawWithPow) {
    const Tait eos = water(0.0);
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> rho(900.0, 1200.0);
    for (int k = 0; k < 100000; ++k) {
        const double r = rho(rng);
        ASSERT_EQ(eos.tait_pressure(r), eos.B * (std::pow(r / 1000.0, 7.0) - 1.0)) << r;
    }
    const Tait other(TaitParams{1000.0, 24.0, 7.5, 0.0, true});
    EXPECT_EQ(other.tait_pressure(1010.0), other.B * (std::pow(1.01, 7.5) - 1.0));
}

// update_many is update() on each density to the bit: flags, kept densities and pressures, over the
// densities a run sees and the edges (the flag's threshold, NaN, zero, out of power_seven's range), with
// and without the flag and the tension, gamma = 7 and not, and lengths that end inside a chunk.
TEST(Tait, UpdateManyIsUpdateOnEach) {
    std::mt19937_64 rng(12);
    std::uniform_real_distribution<double> run(930.0, 1100.0), wide(-100.0, 3000.0);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<double> in;
    for (int k = 0; k < 3001; ++k) in.push_back(k % 10 ? run(rng) : wide(rng));
    for (double r : {950.0, 1000.0, 0.0, -0.0, nan, 499.0, 2001.0, 1e300, std::nextafter(950.0, 0.0)}) in.push_back(r);
    for (const Tait& eos : {water(0.95, true), water(0.95, false), water(0.0, true), Tait(TaitParams{1000.0, 24.0, 7.5, 0.95, true})}) {
        for (std::size_t n : {in.size(), std::size_t{255}, std::size_t{1}}) {
            std::vector<double> rho(in.begin(), in.begin() + n), p(n, -1.0);
            std::vector<std::uint8_t> flag(n, 2);
            eos.update_many(rho.data(), p.data(), flag.data(), static_cast<std::ptrdiff_t>(n));
            long differ = 0;
            for (std::size_t i = 0; i < n; ++i) {
                const DensityUpdate u = eos.update(in[i]);
                const auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
                differ += flag[i] != u.free_surface || !same(rho[i], u.rho) || !same(p[i], u.p);
            }
            EXPECT_EQ(differ, 0) << "gamma " << eos.params.gamma << ", beta " << eos.params.free_surface_ratio << ", n " << n;
        }
    }
}

}  // namespace
}  // namespace surge
