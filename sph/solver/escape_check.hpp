// SPDX-License-Identifier: BSD-3-Clause
// Where a particle is with respect to the solids: inside the fluid region, through a wall of the tank or
// an obstacle (the run is broken), or gone over the walls of an open tank (a splash leaving the domain,
// as water leaves interFoam's atmosphere).
#pragma once

#include <cmath>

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

// True when x is deeper than `tolerance` inside the box.
template <int Dim>
SURGE_HD bool deep_inside(const Vec<Dim>& x, const Box<Dim>& b, double tolerance) {
    for (int a = 0; a < Dim; ++a)
        if (x[a] <= b.lo[a] + tolerance || x[a] >= b.hi[a] - tolerance) return false;
    return true;
}

template <int Dim>
SURGE_HD Whereabouts whereabouts(const Vec<Dim>& x, const Box<Dim>& tank, const EscapeParams& p) {
    constexpr int up = Dim - 1;
    if (!std::isfinite(x.sum())) return Whereabouts::through_wall;
    bool beside = false;  // outside the tank's footprint
    for (int a = 0; a < up; ++a) beside |= x[a] < tank.lo[a] - p.tolerance || x[a] > tank.hi[a] + p.tolerance;
    const bool above = x[up] > tank.hi[up] + p.tolerance;
    if (p.open_top && above && (beside || x[up] > p.ceiling)) return Whereabouts::escaped;
    if (x[up] < tank.lo[up] - p.tolerance || (above && !p.open_top)) return Whereabouts::through_wall;
    if (beside && !above) return Whereabouts::through_wall;
    return Whereabouts::inside;
}

// What the run loop's guard asks of every particle after a step, as one predicate the host and a
// device evaluate alike: is it through a wall or an obstacle, gone over an open tank's walls, or
// outside the density band around rho0?
template <int Dim>
struct ParticleGuard {
    Box<Dim> tank;
    EscapeParams escape;
    const Box<Dim>* obstacles;  // n_obstacles boxes, in the memory of whoever evaluates
    int n_obstacles;
    double rho0;          // [kg/m^3]
    double density_band;  // |rho / rho0 - 1| beyond this stops the run [-]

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

    // The particle needs the guard's attention (a stop, or a removal).
    SURGE_HD bool flagged(const Vec<Dim>& x, double rho) const {
        return out_of_band(rho) || where_is(x) != Whereabouts::inside;
    }
};

// How many fluid particles the guard flags (host, in parallel): nearly every step none, and the run loop
// then skips its serial pass that names them.
template <int Dim>
long count_flagged(const ParticleGuard<Dim>& g, const FluidParticles<Dim>& f) {
    long flagged = 0;
#pragma omp parallel for schedule(static) reduction(+ : flagged)
    for (Index i = 0; i < f.size(); ++i) flagged += g.flagged(f.x[i], f.rho[i]);
    return flagged;
}

}  // namespace surge
