// SPDX-License-Identifier: BSD-3-Clause
// Where a particle is with respect to the solids: inside the fluid region, through a wall of the tank or
// an obstacle (the run is broken), or gone over the walls of an open tank (a splash leaving the domain,
// as water leaves interFoam's atmosphere); and whether its density or its speed has left what weak
// compressibility describes.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "boundaries/wall_geometry.hpp"
#include "core/device.hpp"
#include "particles/fluid_particles.hpp"

namespace surge {

enum class Whereabouts { inside, through_wall, escaped };

struct EscapeParams {
    double tolerance;  // [m] how far behind a wall plane a particle may be before it has crossed it
    bool open_top;
    double ceiling;    // [m] height above which an open tank's particle has left for good
};

// True when x is deeper than `tolerance` inside the box (a NaN coordinate counts as inside). | and not
// ||, here and in ParticleGuard: no branch, so a loop over the particles vectorises.
template <int Dim>
SURGE_HD bool deep_inside(const Vec<Dim>& x, const Box<Dim>& b, double tolerance) {
    bool off = false;
    for (int a = 0; a < Dim; ++a) off |= (x[a] <= b.lo[a] + tolerance) | (x[a] >= b.hi[a] - tolerance);
    return !off;
}

// Where x lies against the tank's planes, each a comparison without a branch: what whereabouts() and
// the guard's per-step count (ParticleGuard::outside_tank_or_band) decide from.
struct TankSides {
    bool finite;        // the coordinates' sum is finite (no NaN, no infinity)
    bool below;         // under the floor, beyond the tolerance
    bool beside;        // outside the tank's footprint
    bool above;         // over the tank's top
    bool over_ceiling;  // over an open tank's ceiling
};

template <int Dim>
SURGE_HD TankSides tank_sides(const Vec<Dim>& x, const Box<Dim>& tank, const EscapeParams& p) {
    constexpr int up = Dim - 1;
    double sum = x[0];  // not Eigen's sum(), which kept the count's loop scalar (in 3D it adds x1 + x2 first)
    for (int a = 1; a < Dim; ++a) sum += x[a];
    bool beside = false;
    for (int a = 0; a < up; ++a) beside |= (x[a] < tank.lo[a] - p.tolerance) | (x[a] > tank.hi[a] + p.tolerance);
    return {std::isfinite(sum), x[up] < tank.lo[up] - p.tolerance, beside, x[up] > tank.hi[up] + p.tolerance,
            x[up] > p.ceiling};
}

template <int Dim>
SURGE_HD Whereabouts whereabouts(const Vec<Dim>& x, const Box<Dim>& tank, const EscapeParams& p) {
    const TankSides s = tank_sides(x, tank, p);
    if (!s.finite) return Whereabouts::through_wall;
    if (p.open_top && s.above && (s.beside || s.over_ceiling)) return Whereabouts::escaped;
    if (s.below || (s.above && !p.open_top)) return Whereabouts::through_wall;
    if (s.beside && !s.above) return Whereabouts::through_wall;
    return Whereabouts::inside;
}

// What the run loop's guard asks of every particle after a step, as one predicate the host and a
// device evaluate alike: is it through a wall or an obstacle, gone over an open tank's walls, outside
// the density band around rho0, or faster than sound? The last: weak compressibility holds for Mach
// numbers |v| / c0 well below 1 (density errors ~ Mach^2), and c0 = sqrt(200 g H) is some 10 times the
// fastest surge, so a particle past c0 is being driven by a numerical failure, not by the flow.
template <int Dim>
struct ParticleGuard {
    Box<Dim> tank;
    EscapeParams escape;
    const Box<Dim>* obstacles;  // n_obstacles boxes, in the memory of whoever evaluates
    int n_obstacles;
    double rho0;          // [kg/m^3]
    double density_band;  // |rho / rho0 - 1| beyond this stops the run [-]
    double max_speed;     // [m/s] c0: a faster particle stops the run

    SURGE_HD Whereabouts where_is(const Vec<Dim>& x) const {
        Whereabouts w = whereabouts(x, tank, escape);
        for (int b = 0; b < n_obstacles; ++b)
            if (deep_inside(x, obstacles[b], escape.tolerance)) w = Whereabouts::through_wall;
        return w;
    }

    SURGE_HD bool out_of_band(double rho) const {
        const double e = rho / rho0 - 1.0;
        return (e < 0 ? -e : e) > density_band;
    }

    // |v| > max_speed (a NaN velocity is not: its non-finite time step stops the run first).
    SURGE_HD bool too_fast(const Vec<Dim>& v) const {
        double v2 = v[0] * v[0];  // by hand, not squaredNorm(): the count's loop stays vectorised
        for (int a = 1; a < Dim; ++a) v2 += v[a] * v[a];
        return v2 > max_speed * max_speed;
    }

    // The particle needs the guard's attention (a stop, or a removal): out_of_band(rho), too_fast(v) or
    // where_is(x) not inside (tests/test_guard_predicate.cpp checks the one against the others).
    SURGE_HD bool flagged(const Vec<Dim>& x, const Vec<Dim>& v, double rho) const {
        bool out = outside_tank_band_or_speed(x, v, rho);
        for (int b = 0; b < n_obstacles; ++b) out |= deep_inside(x, obstacles[b], escape.tolerance);
        return out;
    }

    // flagged() but for the obstacles, without a branch: whereabouts() is not inside when the sum is not
    // finite, x is below the floor or beside the footprint (through a side wall, or gone over it), or
    // above the top of a closed tank or above an open one's ceiling.
    SURGE_HD bool outside_tank_band_or_speed(const Vec<Dim>& x, const Vec<Dim>& v, double rho) const {
        const TankSides s = tank_sides(x, tank, escape);
        return !s.finite | s.below | s.beside | (s.above & (!escape.open_top | s.over_ceiling)) | out_of_band(rho) |
               too_fast(v);
    }
};

// How many fluid particles the guard flags (host, in parallel): nearly every step none, and the run loop
// then skips its serial pass that names them. flagged() in blocks, the tank, the density band and the
// speed in one sweep, then a sweep per obstacle: each a vectorised loop (a particle at a time, the
// obstacles' loop inside, it was not; 4 ns a particle, 2 % of a 2D step).
template <int Dim>
long count_flagged(const ParticleGuard<Dim>& g, const FluidParticles<Dim>& f) {
    constexpr Index block = 512;
    const Index n = f.size();
    long flagged = 0;
#pragma omp parallel for schedule(static) reduction(+ : flagged)
    for (Index b = 0; b < n; b += block) {
        const Index m = std::min(block, n - b);
        const Vec<Dim>* x = f.x.data() + b;
        const Vec<Dim>* v = f.v.data() + b;
        const Real* rho = f.rho.data() + b;
        std::int64_t out[block];  // 64 bits, as wide as the doubles read: GCC 12 vectorises no narrower
        for (Index k = 0; k < m; ++k) out[k] = g.outside_tank_band_or_speed(x[k], v[k], rho[k]);
        for (int o = 0; o < g.n_obstacles; ++o) {
            const Box<Dim> box = g.obstacles[o];
            const double tol = g.escape.tolerance;
            for (Index k = 0; k < m; ++k) out[k] |= deep_inside(x[k], box, tol);
        }
        for (Index k = 0; k < m; ++k) flagged += out[k];
    }
    return flagged;
}

}  // namespace surge
