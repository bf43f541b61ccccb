// SPDX-License-Identifier: BSD-3-Clause
// Where a particle is with respect to the solids: inside the fluid region, through a wall of the tank or
// an obstacle (the run is broken), or gone over the walls of an open tank (a splash leaving the domain,
// as water leaves interFoam's atmosphere).
#pragma once

#include <cmath>

#include "boundaries/wall_geometry.hpp"

namespace surge {

enum class Whereabouts { inside, through_wall, escaped };

struct EscapeParams {
    double tolerance;  // [m] how far behind a wall plane a particle may be before it has crossed it
    bool open_top;
    double ceiling;    // [m] height above which an open tank's particle has left for good
};

// True when x is deeper than `tolerance` inside the box.
template <int Dim>
bool deep_inside(const Vec<Dim>& x, const Box<Dim>& b, double tolerance) {
    for (int a = 0; a < Dim; ++a)
        if (x[a] <= b.lo[a] + tolerance || x[a] >= b.hi[a] - tolerance) return false;
    return true;
}

template <int Dim>
Whereabouts whereabouts(const Vec<Dim>& x, const Box<Dim>& tank, const EscapeParams& p) {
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

}  // namespace surge
