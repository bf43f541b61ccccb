// SPDX-License-Identifier: BSD-3-Clause
// Mirror planes and Type I wall particles from the solid bodies of a scene.
#include "boundaries/wall_geometry.hpp"

#include <cmath>

namespace surge {

template <int Dim>
std::vector<MirrorPlane<Dim>> mirror_planes(const std::vector<SolidBody<Dim>>& bodies) {
    std::vector<MirrorPlane<Dim>> planes;
    for (std::size_t k = 0; k < bodies.size(); ++k) {
        const SolidBody<Dim>& b = bodies[k];
        for (int a = 0; a < Dim; ++a)
            for (int high = 0; high < 2; ++high) {
                if (!b.closed_faces[2 * a + high]) continue;
                MirrorPlane<Dim> pl;
                pl.axis = a;
                pl.position = high ? b.box.hi[a] : b.box.lo[a];
                // Tank: fluid is inside, so in front of the low face is +1. Obstacle: the opposite.
                const Real inward = high ? -1.0 : 1.0;
                pl.side = b.fluid_inside ? inward : -inward;
                pl.bounded = !b.fluid_inside;
                pl.face = b.box;
                pl.body = static_cast<Index>(k);
                planes.push_back(pl);
            }
    }
    return planes;
}

template <int Dim>
WallParticles<Dim> make_wall_particles(const std::vector<SolidBody<Dim>>& bodies, Real dx) {
    WallParticles<Dim> w;
    for (std::size_t k = 0; k < bodies.size(); ++k) {
        const SolidBody<Dim>& b = bodies[k];
        // The lattice box sits dx/2 behind the wall surface: outside the tank, inside an obstacle.
        const Real offset = b.fluid_inside ? 0.5 * dx : -0.5 * dx;
        Vec<Dim> lo = b.box.lo.array() - offset;
        Vec<Dim> hi = b.box.hi.array() + offset;
        std::array<int, Dim> n;
        Index total = 1;
        for (int a = 0; a < Dim; ++a) {
            n[a] = std::max(1, static_cast<int>(std::lround((hi[a] - lo[a]) / dx)));
            total *= n[a] + 1;
        }
        for (Index flat = 0; flat < total; ++flat) {
            std::array<int, Dim> c;
            Index rest = flat;
            for (int a = 0; a < Dim; ++a) {
                c[a] = static_cast<int>(rest % (n[a] + 1));
                rest /= n[a] + 1;
            }
            bool on_closed_face = false;
            for (int a = 0; a < Dim; ++a) {
                if (c[a] == 0 && b.closed_faces[2 * a]) on_closed_face = true;
                if (c[a] == n[a] && b.closed_faces[2 * a + 1]) on_closed_face = true;
            }
            if (!on_closed_face) continue;
            Vec<Dim> x;
            for (int a = 0; a < Dim; ++a) x[a] = lo[a] + (hi[a] - lo[a]) * c[a] / n[a];
            w.x.push_back(x);
            w.body.push_back(static_cast<Index>(k));
        }
    }
    return w;
}

template std::vector<MirrorPlane<2>> mirror_planes(const std::vector<SolidBody<2>>&);
template std::vector<MirrorPlane<3>> mirror_planes(const std::vector<SolidBody<3>>&);
template WallParticles<2> make_wall_particles(const std::vector<SolidBody<2>>&, Real);
template WallParticles<3> make_wall_particles(const std::vector<SolidBody<3>>&, Real);

}  // namespace surge
