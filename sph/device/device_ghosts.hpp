// SPDX-License-Identifier: BSD-3-Clause
// Type II ghosts (boundaries/mirror_ghosts.hpp) made in device memory: each fluid particle counts its
// mirror images, a scan gives each particle its first slot, and a second pass writes the images there.
// Both passes call for_each_mirror_image, so the ghosts and their order are the host GhostMaker's.
#pragma once

#include <cstdint>

#include "boundaries/mirror_ghosts.hpp"
#include "device/lambda.hpp"

namespace surge {

template <class Backend, int Dim>
struct DeviceGhosts {
    template <class U>
    using Buf = typename Backend::template Buffer<U>;

    Buf<MirrorPlane<Dim>> planes;
    int n_planes = 0;
    Real reach = 0;  // support radius [m]
    GhostVelocity velocity = GhostVelocity::mirrored;
    Buf<Index> count, first;
    Buf<Vec<Dim>> x, v;
    Buf<Index> source, body;  // the fluid particle mirrored; the body of the subset's first plane
    Buf<std::uint8_t> flipped;  // bit a: reflected across a plane normal to axis a
    Index size = 0;
    typename Backend::Workspace ws;

    explicit DeviceGhosts(const GhostMaker<Dim>& maker)
        : n_planes(static_cast<int>(maker.planes.size())), reach(maker.reach), velocity(maker.velocity) {
        Backend::upload(planes, maker.planes);
    }

    void make(const Vec<Dim>* fx, const Vec<Dim>* fv, Index n) {
        size = 0;
        if (n_planes == 0) return;
        const MirrorPlane<Dim>* pl = Backend::data(planes);
        const int np = n_planes;
        const Real r = reach;
        const GhostVelocity vel = velocity;
        count.resize(n);
        first.resize(n);
        Index* c = Backend::data(count);
        Backend::for_each(n, SURGE_LAMBDA(Index i) {
            Index images = 0;
            for_each_mirror_image(pl, np, r, vel, fx[i], fv[i],
                                  [&](const Vec<Dim>&, const Vec<Dim>&, Index, std::uint8_t) { ++images; });
            c[i] = images;
        });
        size = Backend::exclusive_scan(count, first, n, ws);
        x.resize(size);
        v.resize(size);
        source.resize(size);
        body.resize(size);
        flipped.resize(size);
        const Index* f = Backend::data(first);
        Vec<Dim>* gx = Backend::data(x);
        Vec<Dim>* gv = Backend::data(v);
        Index* gs = Backend::data(source);
        Index* gb = Backend::data(body);
        std::uint8_t* gf = Backend::data(flipped);
        Backend::for_each(n, SURGE_LAMBDA(Index i) {
            Index k = f[i];
            for_each_mirror_image(pl, np, r, vel, fx[i], fv[i],
                                  [&](const Vec<Dim>& xg, const Vec<Dim>& vg, Index b, std::uint8_t flip) {
                                      gx[k] = xg;
                                      gv[k] = vg;
                                      gs[k] = i;
                                      gb[k] = b;
                                      gf[k] = flip;
                                      ++k;
                                  });
        });
    }

    // The ghosts' velocities from new fluid velocities fv, the fluid not having moved since make().
    void update_velocities(const Vec<Dim>* fv) {
        const Index* gs = Backend::data(source);
        const std::uint8_t* gf = Backend::data(flipped);
        Vec<Dim>* gv = Backend::data(v);
        const GhostVelocity vel = velocity;
        Backend::for_each(size, SURGE_LAMBDA(Index k) { gv[k] = ghost_velocity(fv[gs[k]], gf[k], vel); });
    }
};

}  // namespace surge
