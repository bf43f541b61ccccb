// SPDX-License-Identifier: BSD-3-Clause
// A lower bound on how far a point lies from every wall source: ghosts, Adami dummies and Type I wall
// particles all lie in the solid (boundaries/mirror_ghosts.hpp: an obstacle's ghost is kept only inside
// its body; a tank ghost lies behind a closed face), so
//
//   |x - x_b| >= d(x) = min( min over the tank's closed faces of max(0, distance in front of the face),
//                            min over obstacles of the distance to the box )
//
// Verlet lists skip the wall searches of a particle that stays farther than the support from it.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "boundaries/wall_geometry.hpp"

namespace surge {

template <int Dim>
Real distance_to_solid(const std::vector<SolidBody<Dim>>& bodies, const Vec<Dim>& x) {
    Real d = std::numeric_limits<Real>::infinity();
    for (const SolidBody<Dim>& b : bodies) {
        if (b.fluid_inside) {
            for (int a = 0; a < Dim; ++a) {
                if (b.closed_faces[2 * a]) d = std::min(d, std::max(Real(0), x[a] - b.box.lo[a]));
                if (b.closed_faces[2 * a + 1]) d = std::min(d, std::max(Real(0), b.box.hi[a] - x[a]));
            }
        } else {
            Real out2 = 0;  // squared distance to the box, 0 inside
            for (int a = 0; a < Dim; ++a) {
                const Real e = std::max({b.box.lo[a] - x[a], Real(0), x[a] - b.box.hi[a]});
                out2 += e * e;
            }
            d = std::min(d, std::sqrt(out2));
        }
    }
    return d;
}

}  // namespace surge
