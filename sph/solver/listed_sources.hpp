// SPDX-License-Identifier: BSD-3-Clause
// What a rate pass over Verlet lists reads (solver/verlet_lists.hpp): the fluid's own fields, so a list
// row's fluid indices are the particles themselves, with p / rho^2 beside them; and a block of the ghosts
// and Adami wall dummies in the cell order of a list of their own, rebuilt every pass (their set follows
// the fluid), the dummies' fields extrapolated from the fluid view. On-face sensors read the two views
// in turn, as they read the combined block without lists (measure/pressure_sensor.hpp).
//
//   fluid view:    slot i = fluid i (its x, v, rho, p and m are f's; p_rho2 and body are this class's)
//   boundary view: ghosts and dummies, boundary_cells' slot k
//
// The fluid is not copied: the pass reads the same values from f as from a copy, so the same bits, at a
// sixth of the writes (bench/README.md).
#pragma once

#include <omp.h>

#include <algorithm>
#include <vector>

#include "boundaries/mirror_ghosts.hpp"
#include "neighbours/cell_list.hpp"
#include "solver/dummy_extrapolation.hpp"
#include "solver/neighbourhood.hpp"
#include "solver/verlet_lists.hpp"

namespace surge {

template <int Dim>
class ListedSources {
public:
    // Fluid f, ghosts g and dummies d. The fluid view points into f, which must outlive the pass; the
    // dummies' density, pressure and mass are extrapolate_wall_pressure()'s.
    void gather(const CellGrid<Dim>& grid, const FluidParticles<Dim>& f, const Ghosts<Dim>& g, const WallParticles<Dim>& d) {
        const Index nf = f.size(), ng = g.size(), nd = static_cast<Index>(d.x.size());
        fluid_p_rho2_.resize(nf);
        if (static_cast<Index>(fluid_body_.size()) != nf) fluid_body_.assign(nf, -1);
#pragma omp parallel for schedule(static)
        for (Index i = 0; i < nf; ++i) fluid_p_rho2_[i] = f.p[i] / (f.rho[i] * f.rho[i]);
        fluid_ = {f.x.data(), f.v.data(), f.rho.data(), f.p.data(), f.m.data(), fluid_p_rho2_.data(), fluid_body_.data()};
        boundary_x_.resize(ng + nd);
        std::copy(g.x.begin(), g.x.end(), boundary_x_.begin());
        std::copy(d.x.begin(), d.x.end(), boundary_x_.begin() + ng);
        boundary_cells_.build(grid, boundary_x_);
        block_.resize(ng + nd);
        dummy_slot_.resize(nd);
        const auto& order = boundary_cells_.order();
#pragma omp parallel for schedule(static)
        for (Index k = 0; k < ng + nd; ++k) {
            const Index s = order[k];
            block_.x[k] = boundary_x_[s];
            if (s < ng) {
                const Index i = g.source[s];
                block_.v[k] = g.v[s];
                block_.rho[k] = f.rho[i];
                block_.p[k] = f.p[i];
                block_.m[k] = f.m[i];
                block_.p_rho2[k] = f.p[i] / (f.rho[i] * f.rho[i]);
                block_.body[k] = g.body[s];
            } else {
                dummy_slot_[s - ng] = k;
                block_.v[k] = Vec<Dim>::Zero();
                block_.body[k] = d.body[s - ng];
            }
        }
    }

    // Each dummy's fields from the fluid view over the fluid's cell list `fluid_cells` (the lists'
    // build's: its cells of 2h + skin still hold every fluid particle within 2h of a dummy), V_w [m^Dim].
    template <class Kernel>
    void extrapolate_wall_pressure(const Kernel& kernel, const Tait& eos, const WallPressureAdami2012<Dim>& wall_pressure,
                                   const CellRanges<Dim>& fluid_cells, const WallParticles<Dim>& d, Real V_w) {
        extrapolate_dummies(kernel, eos, wall_pressure, fluid_, fluid_cells, d.x.data(), static_cast<Index>(d.x.size()), V_w,
                            [&](Index w, const DummyFields& u) {
                                const Index k = dummy_slot_[w];
                                block_.p[k] = u.p;
                                block_.rho[k] = u.rho;
                                block_.m[k] = u.m;
                                block_.p_rho2[k] = u.p_rho2;
                            });
    }

    // The ghosts' velocities again, the ghosts not having moved since gather() (kick-drift-kick's last kick).
    void copy_ghost_velocities(const Ghosts<Dim>& g) {
        const Index ng = g.size(), n = static_cast<Index>(block_.x.size());
        const auto& order = boundary_cells_.order();
#pragma omp parallel for schedule(static)
        for (Index k = 0; k < n; ++k)
            if (order[k] < ng) block_.v[k] = g.v[order[k]];
    }

    const SourceView<Dim>& fluid_view() const { return fluid_; }
    const SourceBlock<Dim>& block() const { return block_; }  // ghosts and dummies
    Index dummy_slot(Index w) const { return dummy_slot_[w]; }  // the block's slot of dummy w

    // What an on-face sensor reads (measure/pressure_sensor.hpp): the fluid view over `fluid_cells`,
    // then the ghosts and dummies.
    FaceSources<Dim> face_sources(const CellRanges<Dim>& fluid_cells) const {
        return {{fluid_, view_of(block_)}, {fluid_cells, boundary_cells_.ranges()}, 2};
    }

    // The ghosts and dummies with their cell list, as a body force reads them (measure/body_force.hpp):
    // within each cell in the order of the combined block, which sorts them behind the fluid as stably.
    Neighbourhood<Dim> boundary_neighbourhood(const WallParticles<Dim>& walls, const CellList<Dim>& wall_cells) const {
        return {view_of(block_), boundary_cells_.ranges(), walls.x.data(), wall_cells.ranges()};
    }

    // The neighbourhood a rate pass reads: the fluid and the boundary's sources, the lists' rows and
    // near-wall flags, the Type I walls (and the lists' wall rows, where they hold them).
    ListedNeighbourhood<Dim> neighbourhood(const VerletLists<Dim>& lists, const WallParticles<Dim>& walls,
                                           const CellList<Dim>& wall_cells) const {
        const NeighbourList<Dim>& list = lists.list();
        const NeighbourList<Dim>* wall_list = lists.wall_list();
        return {fluid_,           view_of(block_),          list.row_start(), list.neighbours(), list.reach(), lists.near_walls(),
                boundary_cells_.ranges(), walls.x.data(), wall_cells.ranges(),
                wall_list ? wall_list->row_start() : nullptr, wall_list ? wall_list->neighbours() : nullptr};
    }

private:
    SourceView<Dim> fluid_{};
    std::vector<Real> fluid_p_rho2_;  // p / rho^2 of each fluid particle [m^5/(kg s^2)]
    std::vector<Index> fluid_body_;   // -1: no particle of the fluid view is a boundary
    SourceBlock<Dim> block_;          // ghosts and dummies
    CellList<Dim> boundary_cells_;
    std::vector<Vec<Dim>> boundary_x_;  // ghosts, then dummies: the order before sorting
    std::vector<Index> dummy_slot_;
};

}  // namespace surge
