// SPDX-License-Identifier: BSD-3-Clause
// Wall dummy particles from the solid bodies of a scene (Adami, Hu & Adams 2012).
#include "boundaries/dummy_particles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace surge {

template <int Dim>
WallParticles<Dim> make_dummy_particles(const std::vector<SolidBody<Dim>>& bodies, Real dx, Real reach) {
    WallParticles<Dim> w;
    for (std::size_t k = 0; k < bodies.size(); ++k) {
        const SolidBody<Dim>& b = bodies[k];
        std::array<int, Dim> n;
        std::array<Real, Dim> d;
        std::array<int, Dim> layers;
        for (int a = 0; a < Dim; ++a) {
            n[a] = std::max(1, static_cast<int>(std::lround((b.box.hi[a] - b.box.lo[a]) / dx)));
            d[a] = (b.box.hi[a] - b.box.lo[a]) / n[a];
            // Layer k's centre, (k + 1/2) d behind the face, within reach of the nearest fluid, d/2 in front.
            layers[a] = b.fluid_inside ? std::max(1, static_cast<int>(std::ceil(reach / d[a] - 1.0 - 1e-9))) : 0;
        }
        // Cell-centred lattice over the box, grown by `layers` cells on each side for the tank.
        std::array<int, Dim> count;
        Index total = 1;
        for (int a = 0; a < Dim; ++a) {
            count[a] = n[a] + 2 * layers[a];
            total *= count[a];
        }
        for (Index flat = 0; flat < total; ++flat) {
            Index rest = flat;
            Vec<Dim> x;
            bool keep = true, behind_a_face = false;
            Real nearest_face = std::numeric_limits<Real>::infinity();
            for (int a = 0; a < Dim; ++a) {
                const int c = static_cast<int>(rest % count[a]) - layers[a];
                rest /= count[a];
                x[a] = b.box.lo[a] + (c + 0.5) * d[a];
                if (b.fluid_inside) {
                    // Outside the tank through face a: that face must be closed.
                    if (c < 0) keep = keep && b.closed_faces[2 * a], behind_a_face = true;
                    if (c >= n[a]) keep = keep && b.closed_faces[2 * a + 1], behind_a_face = true;
                } else {
                    if (b.closed_faces[2 * a]) nearest_face = std::min(nearest_face, x[a] - b.box.lo[a]);
                    if (b.closed_faces[2 * a + 1]) nearest_face = std::min(nearest_face, b.box.hi[a] - x[a]);
                }
            }
            const Real d_min = *std::min_element(d.begin(), d.end());
            if (b.fluid_inside ? !(keep && behind_a_face) : nearest_face >= reach - 0.5 * d_min) continue;
            w.x.push_back(x);
            w.body.push_back(static_cast<Index>(k));
        }
    }
    return w;
}

template WallParticles<2> make_dummy_particles(const std::vector<SolidBody<2>>&, Real, Real);
template WallParticles<3> make_dummy_particles(const std::vector<SolidBody<3>>&, Real, Real);

}  // namespace surge
