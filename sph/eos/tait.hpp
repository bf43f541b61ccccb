// SPDX-License-Identifier: BSD-3-Clause
// Tait equation of state for weakly compressible water (Batchelor 1967; Monaghan 1994).
//
//   p = B ((rho / rho0)^gamma - 1),   B = rho0 c0^2 / gamma,   gamma = 7,
//   c0 = sqrt(200 g H) by default (Liu, Chang & An 2009), H the initial water depth.
//
// Free-surface flag (Liu, Chang & An 2009 after Koshizuka et al.): a particle with rho < beta rho0
// (beta = 0.95) is a free-surface particle and its pressure is set to zero.
//
// A flagged particle's density is reset to rho0 (free_surface_density), the density at which the Tait
// law itself gives the p = 0 the flag imposes, so flag and equation of state agree, as in MPS, where the
// flag's p = 0 goes with a density recomputed from the particle positions. Measured alternatives in the
// default dam break: left alone, the continuity density of the jet up the obstacle ran to rho < 0 at
// t = 0.18 s and 1/rho terms blew the run up; held at beta rho0, flagged particles needed 5% compression
// before any pressure resisted, bounced off walls on the Lennard-Jones force alone, and the flow turned
// to spray after the first wall impact.
//
// negative_pressure = false clips the tension the Tait law gives for rho < rho0 to zero (a scene choice).
// That is the equation of state continuous at the flag: with the tension kept, p jumps at beta rho0
// from B (beta^gamma - 1) = -0.30 B (-25 kPa at c0 = 24 m/s) to 0, and a law that is continuous there
// (p = 0 at beta rho0 and at rho0) and monotone must be zero in between.
//
// Elastic (internal) energy per unit mass, the work the pressure law stores, u = int_rho0^rho p/rho'^2 drho':
//   u(rho) = B [ (rho^(gamma-1) / rho0^gamma - 1/rho0) / (gamma - 1) + 1/rho - 1/rho0 ]
// (with the tension clipped, u = 0 below rho0; below beta rho0, where p = 0, u keeps its value at beta rho0).
// E_kin + E_pot + E_elastic is what a conservative WCSPH run keeps: a hydrostatic start stores elastic
// energy that a collapsing column turns into motion.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/device.hpp"
#include "core/power_seven.hpp"
#include "core/vec.hpp"

namespace surge {

struct TaitParams {
    Real reference_density;  // rho0 [kg/m^3]
    Real sound_speed;        // c0 [m/s]
    Real gamma;              // [-]
    Real free_surface_ratio; // beta [-]; 0 switches the flag off
    bool negative_pressure;  // keep the Tait law's tension below rho0 (true: the paper's baseline)
};

// A density update's outcome: the free-surface flag, the density kept and its pressure.
struct DensityUpdate {
    bool free_surface;
    Real rho;  // [kg/m^3]
    Real p;    // [Pa]
};

struct Tait {
    TaitParams params;
    Real B;  // [Pa]

    explicit Tait(const TaitParams& p)
        : params(p), B(p.reference_density * p.sound_speed * p.sound_speed / p.gamma) {}

    SURGE_HD bool is_free_surface(Real rho) const { return rho <= params.free_surface_ratio * params.reference_density; }

    SURGE_HD Real free_surface_density(Real rho) const { return is_free_surface(rho) ? params.reference_density : rho; }

    // Pressure as the Tait law gives it, without the free-surface rule. gamma = 7 without pow's call, to
    // the same bits (core/power_seven.hpp).
    SURGE_HD Real tait_pressure(Real rho) const {
        const Real x = rho / params.reference_density;
        return tait_pressure_from(params.gamma == 7.0 ? power_seven(x) : std::pow(x, params.gamma));
    }

    SURGE_HD Real pressure(Real rho) const {
        if (is_free_surface(rho)) return 0.0;
        return clipped(tait_pressure(rho));
    }

    // A continuity density rho becomes: flagged (rho0, p = 0) or kept, with its pressure.
    SURGE_HD DensityUpdate update(Real rho) const {
        const Real kept = free_surface_density(rho);
        return {is_free_surface(rho), kept, pressure(kept)};
    }

    // update() of rho[0 .. n) in place, with their flags and pressures, to the same bits (host). In two
    // sweeps: each density's x^7 without a branch, the loop vectorised, then pressure() for the few whose
    // x^7 that cannot prove (core/power_seven.hpp). One call at a time, the seventh power's chain of
    // multiply-adds and its branches took 6.6 % of a 2D step on one thread (bench/README.md).
    void update_many(Real* rho, Real* p, std::uint8_t* free_surface, std::ptrdiff_t n) const {
        constexpr std::ptrdiff_t chunk = 256;
        // A local copy, so that the stores through rho, p and free_surface need not be assumed to change it.
        const Tait eos = *this;
        for (std::ptrdiff_t b = 0; b < n; b += chunk) {
            const std::ptrdiff_t e = std::min(n, b + chunk);
            std::uint8_t needs_pow[chunk];
            for (std::ptrdiff_t i = b; i < e; ++i) {
                const Real kept = eos.free_surface_density(rho[i]);
                const PowerSeven q = try_power_seven(kept / eos.params.reference_density);
                free_surface[i] = eos.is_free_surface(rho[i]);
                // pressure(kept) where q is exact and gamma = 7
                p[i] = eos.is_free_surface(kept) ? 0.0 : eos.clipped(eos.tait_pressure_from(q.s));
                rho[i] = kept;
                needs_pow[i - b] = !(q.exact && eos.params.gamma == 7.0);
            }
            for (std::ptrdiff_t i = b; i < e; ++i)
                if (needs_pow[i - b]) p[i] = pressure(rho[i]);
        }
    }

    SURGE_HD Real elastic_energy(Real rho) const {
        const Real rho0 = params.reference_density;
        if (rho < rho0 && !params.negative_pressure) return 0.0;
        const Real r = std::max(rho, params.free_surface_ratio * rho0);
        const Real g = params.gamma;
        return B * ((std::pow(r, g - 1.0) / std::pow(rho0, g) - 1.0 / rho0) / (g - 1.0) + 1.0 / r - 1.0 / rho0);
    }

    SURGE_HD Real density(Real p) const {
        return params.reference_density * std::pow(p / B + 1.0, 1.0 / params.gamma);
    }

    // Hydrostatic density at depth d below the surface: p = rho0 g d through the Tait law,
    // so still water starts in equilibrium.
    SURGE_HD Real hydrostatic_density(Real depth, Real g) const {
        return density(params.reference_density * g * depth);
    }

    // Local sound speed c = c0 (rho/rho0)^((gamma-1)/2).
    SURGE_HD Real sound_speed(Real rho) const {
        return params.sound_speed * std::pow(rho / params.reference_density, 0.5 * (params.gamma - 1.0));
    }

private:
    // The Tait law's pressure from (rho / rho0)^gamma.
    SURGE_HD Real tait_pressure_from(Real x_gamma) const { return B * (x_gamma - 1.0); }

    // Tension kept or, with negative_pressure = false, clipped to zero.
    SURGE_HD Real clipped(Real p) const { return (p < 0.0 && !params.negative_pressure) ? 0.0 : p; }
};

}  // namespace surge
