// SPDX-License-Identifier: BSD-3-Clause
// The source block a rate pass reads: fluid, ghosts and Adami wall dummies, sorted into cell order with
// their cell list, each slot holding what a pair reads of its neighbour (particles/fluid_particles.hpp);
// the dummies' pressure extrapolated from the fluid around them (Adami, Hu & Adams 2012).
#pragma once

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "boundaries/mirror_ghosts.hpp"
#include "eos/tait.hpp"
#include "neighbours/cell_list.hpp"
#include "solver/dummy_extrapolation.hpp"

namespace surge {

template <int Dim>
class SourceAssembly {
public:
    // Sorts fluid f, ghosts g and dummies d into cell order and copies their fields (the dummies'
    // pressure, density and mass are extrapolate_wall_pressure()'s).
    void gather(const CellGrid<Dim>& grid, const FluidParticles<Dim>& f, const Ghosts<Dim>& g, const WallParticles<Dim>& d) {
        stale_ = false;
        const Index nf = f.size(), ng = g.size();
        const Index n = nf + ng + static_cast<Index>(d.x.size());
        all_x_.resize(n);
        std::copy(f.x.begin(), f.x.end(), all_x_.begin());
        std::copy(g.x.begin(), g.x.end(), all_x_.begin() + nf);
        std::copy(d.x.begin(), d.x.end(), all_x_.begin() + nf + ng);
        cells_.build(grid, all_x_);
        dummy_slot_.resize(d.x.size());
        const auto& order = cells_.order();
#pragma omp parallel for schedule(static)
        for (Index k = 0; k < n; ++k)
            if (order[k] >= nf + ng) dummy_slot_[order[k] - nf - ng] = k;
        copy_fields(f, g, d);
    }

    // The velocities again, the fluid and its ghosts having only been kicked since gather(): positions,
    // densities and pressures stand, and so do the dummies' extrapolated fields (no a_w: fixed walls).
    // Nothing while the block is stale.
    void copy_velocities(const FluidParticles<Dim>& f, const Ghosts<Dim>& g) {
        if (stale_) return;
        const Index nf = f.size(), ng = g.size();
        const auto& order = cells_.order();
        const Index n = static_cast<Index>(order.size());
#pragma omp parallel for schedule(static)
        for (Index k = 0; k < n; ++k) {
            const Index s = order[k];
            if (s < nf) block_.v[k] = f.v[s];
            else if (s < nf + ng) block_.v[k] = g.v[s - nf];
        }
    }

    // Each dummy's pressure from the fluid sources around it (boundaries/wall_pressure_adami.hpp), its
    // density from the equation of state and its mass from its volume V_w [m^Dim].
    template <class Kernel>
    void extrapolate_wall_pressure(const Kernel& kernel, const Tait& eos, const WallPressureAdami2012<Dim>& wall_pressure,
                                   const WallParticles<Dim>& d, Real V_w) {
        // Reads fluid slots only, writes dummy slots only: no race.
        extrapolate_dummies(kernel, eos, wall_pressure, view_of(block_), cells_.ranges(), d.x.data(),
                            static_cast<Index>(d.x.size()), V_w, [&](Index w, const DummyFields& u) {
                                const Index k = dummy_slot_[w];
                                block_.p[k] = u.p;
                                block_.rho[k] = u.rho;
                                block_.m[k] = u.m;
                                block_.p_rho2[k] = u.p_rho2;
                            });
    }

    // The state has moved on without a gather() (a pass over Verlet lists that does not read the block):
    // block() and cells() refuse until the next one, so a reader that did not ask for it fails at once.
    void mark_stale() { stale_ = true; }
    bool stale() const { return stale_; }

    const SourceBlock<Dim>& block() const { return fresh().block_; }
    const CellList<Dim>& cells() const { return fresh().cells_; }
    Index dummy_slot(Index w) const { return dummy_slot_[w]; }  // the block's slot of dummy w

private:
    // gather()'s fields, in the cell order it found.
    void copy_fields(const FluidParticles<Dim>& f, const Ghosts<Dim>& g, const WallParticles<Dim>& d) {
        const Index nf = f.size(), ng = g.size();
        const Index n = nf + ng + static_cast<Index>(d.x.size());
        block_.resize(n);
        const auto& order = cells_.order();
#pragma omp parallel for schedule(static)
        for (Index k = 0; k < n; ++k) {
            const Index s = order[k];
            if (s >= nf + ng) {
                block_.x[k] = all_x_[s];
                block_.v[k] = Vec<Dim>::Zero();
                block_.body[k] = d.body[s - nf - ng];
                continue;  // rho, p, m: extrapolate_wall_pressure()
            }
            const bool ghost = s >= nf;
            const Index i = ghost ? g.source[s - nf] : s;
            block_.x[k] = all_x_[s];
            block_.v[k] = ghost ? g.v[s - nf] : f.v[i];
            block_.rho[k] = f.rho[i];
            block_.p[k] = f.p[i];
            block_.m[k] = f.m[i];
            block_.p_rho2[k] = f.p[i] / (f.rho[i] * f.rho[i]);
            block_.body[k] = ghost ? g.body[s - nf] : -1;
        }
    }

    const SourceAssembly& fresh() const {
        if (stale_) throw std::logic_error("the combined source block lags the state: gather it first (Simulation::ensure_sources)");
        return *this;
    }

    bool stale_ = false;
    SourceBlock<Dim> block_;
    CellList<Dim> cells_;
    std::vector<Vec<Dim>> all_x_;    // fluid, ghosts, dummies: the order before sorting
    std::vector<Index> dummy_slot_;
};

}  // namespace surge
