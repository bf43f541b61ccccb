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
#include "boundaries/wall_pressure_adami.hpp"
#include "neighbours/cell_list.hpp"
#include "solver/neighbourhood.hpp"
#include "solver/verlet_lists.hpp"

namespace surge {

template <int Dim>
class ListedSources {
public:
    // The fluid view of state f: its own arrays, with p / rho^2 beside them. It points into f, which must
    // outlive the pass; the dummies' pressure is extrapolated from it before gather_boundary().
    void view_fluid(const FluidParticles<Dim>& f) {
        const Index nf = f.size();
        fluid_p_rho2_.resize(nf);
        if (static_cast<Index>(fluid_body_.size()) != nf) fluid_body_.assign(nf, -1);
#pragma omp parallel for schedule(static)
        for (Index i = 0; i < nf; ++i) fluid_p_rho2_[i] = f.p[i] / (f.rho[i] * f.rho[i]);
        fluid_ = {f.x.data(), f.v.data(), f.rho.data(), f.p.data(), f.m.data(), fluid_p_rho2_.data(), fluid_body_.data()};
    }

    // Ghosts g (of fluid f) and dummies d in the cell order of their own list; dummy w's density,
    // pressure and mass from wall[w] (null without dummies).
    void gather_boundary(const CellGrid<Dim>& grid, const FluidParticles<Dim>& f, const Ghosts<Dim>& g,
                         const WallParticles<Dim>& d, const DummyFields* wall) {
        const Index ng = g.size(), nd = static_cast<Index>(d.x.size());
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
                const Index w = s - ng;
                dummy_slot_[w] = k;
                block_.v[k] = Vec<Dim>::Zero();
                block_.rho[k] = wall[w].rho;
                block_.p[k] = wall[w].p;
                block_.m[k] = wall[w].m;
                block_.p_rho2[k] = wall[w].p_rho2;
                block_.body[k] = d.body[w];
            }
        }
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
