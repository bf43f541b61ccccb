// SPDX-License-Identifier: BSD-3-Clause
// The source block in device memory (the host's is solver/source_assembly.hpp): fluid, ghosts and Adami
// wall dummies sorted by cell, each slot what a pair reads of its neighbour, the dummies' pressure
// extrapolated by the function the host uses (WallPressureAdami2012::pressure_at).
#pragma once

#include "boundaries/wall_geometry.hpp"
#include "boundaries/wall_pressure_adami.hpp"
#include "device/device_cell_list.hpp"
#include "device/device_ghosts.hpp"
#include "device/lambda.hpp"
#include "solver/neighbourhood.hpp"

namespace surge {

// What the source block and a rate pass read of a fluid state.
template <int Dim>
struct DeviceStateView {
    const Vec<Dim>* x;
    const Vec<Dim>* v;
    const Real* rho;
    const Real* p;
    const Real* m;
};

template <class Backend, int Dim>
struct DeviceSources {
    template <class U>
    using Buf = typename Backend::template Buffer<U>;

    Buf<Vec<Dim>> x, v;
    Buf<Real> rho, p, m, p_rho2;
    Buf<Index> body;  // -1 fluid, else the body of the ghost or dummy
    DeviceCellList<Backend, Dim> cells;
    Buf<Vec<Dim>> all_x;  // fluid, ghosts, dummies: the order before sorting
    Index nd;             // Adami wall dummies (fixed)
    Real dummy_volume;    // V_w [m^Dim]
    WallPressureAdami2012<Dim> wall_pressure;
    Buf<Vec<Dim>> dummy_x;
    Buf<Index> dummy_body, dummy_slot;

    DeviceSources(const WallParticles<Dim>& dummies, Real V_w, const Vec<Dim>& gravity)
        : nd(static_cast<Index>(dummies.x.size())), dummy_volume(V_w), wall_pressure{gravity} {
        Backend::upload(dummy_x, dummies.x);
        Backend::upload(dummy_body, dummies.body);
        dummy_slot.resize(nd);
    }

    SourceView<Dim> view() const {
        return {Backend::data(x), Backend::data(v), Backend::data(rho), Backend::data(p),
                Backend::data(m), Backend::data(p_rho2), Backend::data(body)};
    }

    // Sorts the nf fluid particles of s, the ghosts g and the dummies into cell order and copies their
    // fields (the dummies' pressure, density and mass are extrapolate_wall_pressure()'s).
    void gather(const CellGrid<Dim>& grid, DeviceStateView<Dim> s, Index nf, const DeviceGhosts<Backend, Dim>& g) {
        const Index ng = g.size, ns = nf + g.size + nd;
        all_x.resize(ns);
        Vec<Dim>* ax = Backend::data(all_x);
        const Vec<Dim>* gx = Backend::data(g.x);
        const Vec<Dim>* dx = Backend::data(dummy_x);
        Backend::for_each(ns, SURGE_LAMBDA(Index k) { ax[k] = k < nf ? s.x[k] : k < nf + ng ? gx[k - nf] : dx[k - nf - ng]; });
        cells.build(grid, ax, ns);
        if (nd > 0) {
            const Index* order = Backend::data(cells.order);
            Index* slot = Backend::data(dummy_slot);
            Backend::for_each(ns, SURGE_LAMBDA(Index k) {
                if (order[k] >= nf + ng) slot[order[k] - nf - ng] = k;
            });
        }
        copy_fields(s, nf, g);
    }

    // The fields again, in the order gather() found: the particles have not moved since.
    void copy_fields(DeviceStateView<Dim> s, Index nf, const DeviceGhosts<Backend, Dim>& g) {
        const Index ng = g.size, ns = nf + g.size + nd;
        x.resize(ns);
        v.resize(ns);
        rho.resize(ns);
        p.resize(ns);
        m.resize(ns);
        p_rho2.resize(ns);
        body.resize(ns);
        const Vec<Dim>* ax = Backend::data(all_x);
        const Index* order = Backend::data(cells.order);
        const Vec<Dim>* gv = Backend::data(g.v);
        const Index* gsource = Backend::data(g.source);
        const Index* gbody = Backend::data(g.body);
        const Index* dbody = Backend::data(dummy_body);
        Vec<Dim>* sx = Backend::data(x);
        Vec<Dim>* sv = Backend::data(v);
        Real* srho = Backend::data(rho);
        Real* sp = Backend::data(p);
        Real* sm = Backend::data(m);
        Real* sp_rho2 = Backend::data(p_rho2);
        Index* sbody = Backend::data(body);
        Backend::for_each(ns, SURGE_LAMBDA(Index k) {
            const Index from = order[k];
            if (from >= nf + ng) {  // a wall dummy: rho, p, m are extrapolated
                sx[k] = ax[from];
                sv[k] = Vec<Dim>::Zero();
                sbody[k] = dbody[from - nf - ng];
                return;
            }
            const bool ghost = from >= nf;
            const Index i = ghost ? gsource[from - nf] : from;
            sx[k] = ax[from];
            sv[k] = ghost ? gv[from - nf] : s.v[i];
            srho[k] = s.rho[i];
            sp[k] = s.p[i];
            sm[k] = s.m[i];
            sp_rho2[k] = s.p[i] / (s.rho[i] * s.rho[i]);
            sbody[k] = ghost ? gbody[from - nf] : -1;
        });
    }

    // Adami et al. 2012: each dummy's pressure from the fluid around it, as the host's SourceAssembly.
    template <class Kernel>
    void extrapolate_wall_pressure(const Kernel& kernel, const Tait& eos) {
        const WallPressureAdami2012<Dim> wall = wall_pressure;
        const SourceView<Dim> src = view();
        const CellRanges<Dim> ranges = cells.ranges;
        const Vec<Dim>* dx = Backend::data(dummy_x);
        const Index* slot = Backend::data(dummy_slot);
        const Real V_w = dummy_volume;
        Real* sp = Backend::data(p);
        Real* srho = Backend::data(rho);
        Real* sm = Backend::data(m);
        Real* sp_rho2 = Backend::data(p_rho2);
        Backend::for_each(nd, SURGE_LAMBDA(Index w) {
            const DummyFields u = dummy_fields(eos, wall.pressure_at(kernel, src, ranges, dx[w]), V_w);
            const Index k = slot[w];
            sp[k] = u.p;
            srho[k] = u.rho;
            sm[k] = u.m;
            sp_rho2[k] = u.p_rho2;
        });
    }
};

}  // namespace surge
