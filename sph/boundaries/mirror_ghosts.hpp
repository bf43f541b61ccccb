// SPDX-License-Identifier: BSD-3-Clause
// Type II wall particles (Liu & Liu 2003, sec. 4.4.2; Liu, Chang & An 2009): ghosts mirrored across
// the wall planes, carrying the fluid particle's mass, density and pressure and the mirrored velocity,
// so kernel sums near a wall are complete.
//
//   x_g = x_i reflected across each plane within the support radius,  rho_g = rho_i,  p_g = p_i,
//   v_g = v_i with its normal components reversed ("mirrored", the default), or
//   v_g = -v_i ("opposite", Liu & Liu 2003's no-slip ghost).
//
// Why mirrored by default: with opposite ghosts the continuity sum sees v_ij = 2 v_i across the wall, so
// a front running along the floor has ghosts behind it and none ahead and loses density until it
// collapses (measured: the dam-break tip fell to rho = 59 kg/m^3 and the run blew up at t = 0.13 s).
// Mirrored ghosts conserve the wall-normal flux exactly and leave the tangential slip to the viscous term.
//
// Corners: a particle within reach of planes on k different axes gets 2^k - 1 ghosts, one per non-empty
// subset of those planes (reflection across the subset), which fills the corner region of a tank
// (concave) exactly and the foot of an obstacle standing on the floor. On one axis only the nearest
// plane counts. An obstacle face mirrors only particles whose projection falls on the face, so a convex
// obstacle corner gets no ghosts from particles diagonally off it (a deficit: the kernel sum there
// misses the corner's wedge). Inside an obstacle a ghost is kept only where its own face is the nearest
// face of the body: otherwise the images of the two faces of a convex corner overlap and the corner
// holds twice its ghosts, which set still water over a box moving at 0.15 m/s within a second.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "boundaries/wall_geometry.hpp"
#include "particles/fluid_particles.hpp"

namespace surge {

enum class GhostVelocity { mirrored, opposite };

template <int Dim>
struct Ghosts {
    std::vector<Vec<Dim>> x;
    std::vector<Vec<Dim>> v;
    std::vector<Index> source;  // fluid particle mirrored
    std::vector<Index> body;    // body of the first plane of the subset
    std::vector<std::uint8_t> flipped;  // bit a: reflected across a plane normal to axis a

    Index size() const { return static_cast<Index>(x.size()); }
    void clear() {
        x.clear();
        v.clear();
        source.clear();
        body.clear();
        flipped.clear();
    }
    void append(const Ghosts& o) {
        x.insert(x.end(), o.x.begin(), o.x.end());
        v.insert(v.end(), o.v.begin(), o.v.end());
        source.insert(source.end(), o.source.begin(), o.source.end());
        body.insert(body.end(), o.body.begin(), o.body.end());
        flipped.insert(flipped.end(), o.flipped.begin(), o.flipped.end());
    }
};

// The velocity of a ghost of a particle moving at v, reflected across the axes in `flipped`.
template <int Dim>
SURGE_HD Vec<Dim> ghost_velocity(const Vec<Dim>& v, std::uint8_t flipped, GhostVelocity velocity) {
    Vec<Dim> vg = (velocity == GhostVelocity::opposite) ? Vec<Dim>(-v) : v;
    if (velocity == GhostVelocity::mirrored)
        for (int a = 0; a < Dim; ++a)
            if (flipped & (1u << a)) vg[a] = -vg[a];
    return vg;
}

// The ghosts of one fluid particle at x moving at v: emit(x_g, v_g, body, flipped) for each, in the
// same order everywhere (the host's GhostMaker and the device pipeline's count and write passes).
template <int Dim, class Emit>
SURGE_HD void for_each_mirror_image(const MirrorPlane<Dim>* planes, int n_planes, Real reach, GhostVelocity velocity,
                                    const Vec<Dim>& x, const Vec<Dim>& v, Emit&& emit) {
    // Nearest plane in reach on each axis.
    const MirrorPlane<Dim>* near[Dim] = {};
    Real dist[Dim];
    int k = 0;
    for (int p = 0; p < n_planes; ++p) {
        const MirrorPlane<Dim>& pl = planes[p];
        const Real d = pl.distance(x);
        if (d < 0.0 || d >= reach || !pl.covers(x)) continue;
        if (near[pl.axis] == nullptr) ++k;
        else if (d >= dist[pl.axis]) continue;
        near[pl.axis] = &pl;
        dist[pl.axis] = d;
    }
    if (k == 0) return;
    const MirrorPlane<Dim>* used[Dim] = {};
    int n_used = 0;
    for (int a = 0; a < Dim; ++a)
        if (near[a]) used[n_used++] = near[a];
    // True when no other face of the plane's body is closer to xg, measured inside the body.
    auto nearest_face = [&](const MirrorPlane<Dim>& pl, const Vec<Dim>& xg) {
        const Real depth = -pl.distance(xg);
        for (int q = 0; q < n_planes; ++q)
            if (&planes[q] != &pl && planes[q].body == pl.body && -planes[q].distance(xg) < depth) return false;
        return true;
    };
    for (int subset = 1; subset < (1 << n_used); ++subset) {
        Vec<Dim> xg = x;
        bool kept = true;
        Index body = -1;
        std::uint8_t flipped = 0;
        for (int s = 0; s < n_used; ++s) {
            if (!(subset & (1 << s))) continue;
            const MirrorPlane<Dim>& pl = *used[s];
            xg[pl.axis] = 2.0 * pl.position - xg[pl.axis];
            flipped |= static_cast<std::uint8_t>(1u << pl.axis);
            if (body < 0) body = pl.body;
        }
        for (int s = 0; s < n_used; ++s)
            if ((subset & (1 << s)) && used[s]->bounded && !nearest_face(*used[s], xg)) kept = false;
        if (kept) emit(xg, ghost_velocity(v, flipped, velocity), body, flipped);
    }
}

template <int Dim>
struct GhostMaker {
    std::vector<MirrorPlane<Dim>> planes;
    Real reach;  // support radius [m]
    GhostVelocity velocity;

    // In parallel over fixed chunks of the fluid, each into its own part, joined in chunk order: the
    // ghosts come out in the order a serial pass gives, whatever the thread count.
    void make(const FluidParticles<Dim>& fluid, Ghosts<Dim>& out, std::vector<Ghosts<Dim>>& parts) const {
        make_of(fluid, fluid.size(), [](Index k) { return k; }, out, parts);
    }

    // The same ghosts from the candidates alone (ascending fluid indices), when every other particle is
    // known to lie farther than `reach` from every wall (solver/verlet_lists.hpp): a particle makes a ghost
    // only within reach of a face it covers, so the others add none and the ghosts and their order are
    // those of make().
    void make_from(const FluidParticles<Dim>& fluid, const std::vector<Index>& candidates, Ghosts<Dim>& out,
                   std::vector<Ghosts<Dim>>& parts) const {
        make_of(fluid, static_cast<Index>(candidates.size()), [&](Index k) { return candidates[k]; }, out, parts);
    }

    void make(const FluidParticles<Dim>& fluid, Ghosts<Dim>& out) const {
        std::vector<Ghosts<Dim>> parts;
        make(fluid, out, parts);
    }

    // The ghosts' velocities from new fluid velocities, the fluid not having moved since make().
    void update_velocities(const FluidParticles<Dim>& fluid, Ghosts<Dim>& g) const {
#pragma omp parallel for schedule(static)
        for (Index k = 0; k < g.size(); ++k) g.v[k] = ghost_velocity(fluid.v[g.source[k]], g.flipped[k], velocity);
    }

private:
    // The ghosts of particles particle(0 .. count - 1), ascending.
    template <class Particle>
    void make_of(const FluidParticles<Dim>& fluid, Index count, Particle particle, Ghosts<Dim>& out,
                 std::vector<Ghosts<Dim>>& parts) const {
        out.clear();
        if (planes.empty()) return;
        const int chunks = static_cast<int>(std::min<Index>(omp_get_max_threads(), std::max<Index>(1, count / 2048)));
        parts.resize(chunks);
#pragma omp parallel for schedule(static, 1) num_threads(chunks)
        for (int t = 0; t < chunks; ++t) {
            parts[t].clear();
            const Index end = static_cast<Index>(static_cast<std::int64_t>(count) * (t + 1) / chunks);
            for (Index k = static_cast<Index>(static_cast<std::int64_t>(count) * t / chunks); k < end; ++k) {
                const Index i = particle(k);
                mirror_one(fluid.x[i], fluid.v[i], i, parts[t]);
            }
        }
        for (const Ghosts<Dim>& p : parts) out.append(p);
    }

    void mirror_one(const Vec<Dim>& x, const Vec<Dim>& v, Index i, Ghosts<Dim>& out) const {
        for_each_mirror_image(planes.data(), static_cast<int>(planes.size()), reach, velocity, x, v,
                              [&](const Vec<Dim>& xg, const Vec<Dim>& vg, Index body, std::uint8_t flipped) {
                                  out.x.push_back(xg);
                                  out.v.push_back(vg);
                                  out.source.push_back(i);
                                  out.body.push_back(body);
                                  out.flipped.push_back(flipped);
                              });
    }
};

}  // namespace surge
