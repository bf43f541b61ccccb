// SPDX-License-Identifier: BSD-3-Clause
// What a rate pass over Verlet lists reads (solver/verlet_lists.hpp): one source block with the fluid
// in its own order first, so a list row's fluid indices are its slots, then the ghosts and Adami wall
// dummies in the cell order of a list of their own, rebuilt every pass (their set follows the fluid).
//
//   slots [0, n_fluid):                   fluid i = slot i
//   slots [n_fluid, n_fluid + n_boundary): ghosts and dummies, boundary_cells' slot k at n_fluid + k
#pragma once

#include <omp.h>

#include <vector>

#include "boundaries/mirror_ghosts.hpp"
#include "neighbours/cell_list.hpp"
#include "solver/neighbourhood.hpp"
#include "solver/verlet_lists.hpp"

namespace surge {

template <int Dim>
class ListedSources {
public:
    // Fluid f, ghosts g and dummies d; the dummies' density, pressure and mass from `dummy_fields`,
    // the block where extrapolate_wall_pressure() put them, at slot dummy_slot(w).
    template <class DummySlot>
    void gather(const CellGrid<Dim>& grid, const FluidParticles<Dim>& f, const Ghosts<Dim>& g, const WallParticles<Dim>& d,
                const SourceBlock<Dim>& dummy_fields, DummySlot dummy_slot) {
        const Index nf = f.size(), ng = g.size(), nd = static_cast<Index>(d.x.size());
        n_fluid_ = nf;
        boundary_x_.resize(ng + nd);
        std::copy(g.x.begin(), g.x.end(), boundary_x_.begin());
        std::copy(d.x.begin(), d.x.end(), boundary_x_.begin() + ng);
        boundary_cells_.build(grid, boundary_x_);
        block_.resize(nf + ng + nd);
#pragma omp parallel for schedule(static)
        for (Index i = 0; i < nf; ++i) {
            block_.x[i] = f.x[i];
            block_.v[i] = f.v[i];
            block_.rho[i] = f.rho[i];
            block_.p[i] = f.p[i];
            block_.m[i] = f.m[i];
            block_.p_rho2[i] = f.p[i] / (f.rho[i] * f.rho[i]);
            block_.body[i] = -1;
        }
        const auto& order = boundary_cells_.order();
#pragma omp parallel for schedule(static)
        for (Index k = 0; k < ng + nd; ++k) {
            const Index s = order[k], slot = nf + k;
            block_.x[slot] = boundary_x_[s];
            if (s < ng) {
                const Index i = g.source[s];
                block_.v[slot] = g.v[s];
                block_.rho[slot] = f.rho[i];
                block_.p[slot] = f.p[i];
                block_.m[slot] = f.m[i];
                block_.p_rho2[slot] = f.p[i] / (f.rho[i] * f.rho[i]);
                block_.body[slot] = g.body[s];
            } else {
                const Index w = s - ng, from = dummy_slot(w);
                block_.v[slot] = Vec<Dim>::Zero();
                block_.rho[slot] = dummy_fields.rho[from];
                block_.p[slot] = dummy_fields.p[from];
                block_.m[slot] = dummy_fields.m[from];
                block_.p_rho2[slot] = dummy_fields.p_rho2[from];
                block_.body[slot] = d.body[w];
            }
        }
    }

    // The neighbourhood a rate pass reads: these sources, the lists' rows and near-wall flags, the Type I walls
    // (and the lists' wall rows, where they hold them).
    ListedNeighbourhood<Dim> neighbourhood(const VerletLists<Dim>& lists, const WallParticles<Dim>& walls,
                                           const CellList<Dim>& wall_cells) const {
        const NeighbourList<Dim>& list = lists.list();
        const NeighbourList<Dim>* wall_list = lists.wall_list();
        return {view_of(block_),        list.row_start(),         list.neighbours(), n_fluid_, lists.near_walls(),
                boundary_cells_.ranges(), walls.x.data(), wall_cells.ranges(),
                wall_list ? wall_list->row_start() : nullptr, wall_list ? wall_list->neighbours() : nullptr};
    }

    const SourceBlock<Dim>& block() const { return block_; }
    Index n_fluid() const { return n_fluid_; }
    const CellList<Dim>& boundary_cells() const { return boundary_cells_; }

private:
    SourceBlock<Dim> block_;
    Index n_fluid_ = 0;
    CellList<Dim> boundary_cells_;
    std::vector<Vec<Dim>> boundary_x_;  // ghosts, then dummies: the order before sorting
};

}  // namespace surge
