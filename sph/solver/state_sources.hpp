// SPDX-License-Identifier: BSD-3-Clause
// The sources of a state: what its rate passes and its measurements read of the fluid, its ghosts and
// the Adami wall dummies (Adami, Hu & Adams 2012: each dummy's pressure extrapolated from the fluid
// around it). Two blocks hold them:
//
//   combined:  fluid + ghosts + dummies in one cell order (solver/source_assembly.hpp); a pass over
//              cells reads it, and so do the density filter and the neighbour count
//   listed:    the fluid's own arrays + a block of ghosts and dummies (solver/listed_sources.hpp); a
//              pass over Verlet lists reads it, and does not gather the combined block
//
// This class answers which of them holds the refreshed state's dummies and on-face sources, so a
// measurement or a snapshot never reads a block that lags the state.
#pragma once

#include "boundaries/mirror_ghosts.hpp"
#include "boundaries/wall_pressure_adami.hpp"
#include "eos/tait.hpp"
#include "solver/listed_sources.hpp"
#include "solver/neighbourhood.hpp"
#include "solver/phase_times.hpp"
#include "solver/source_assembly.hpp"
#include "solver/verlet_lists.hpp"

namespace surge {

template <int Dim>
class StateSources {
public:
    // The fixed dummies with their volume V_w [m^Dim]; gravity [m/s^2] for their pressure; over_lists:
    // the rate passes run over Verlet lists.
    StateSources(WallParticles<Dim> dummies, Real dummy_volume, const Vec<Dim>& gravity, bool over_lists)
        : dummies_(std::move(dummies)), dummy_volume_(dummy_volume), over_lists_(over_lists) {
        wall_pressure_.gravity = gravity;
    }

    // The combined block of fluid f with ghosts g, the dummies' fields extrapolated into it.
    template <class Kernel>
    void gather_combined(const CellGrid<Dim>& grid, const FluidParticles<Dim>& f, const Ghosts<Dim>& g, const Kernel& kernel,
                         const Tait& eos, PhaseTimes& times) {
        const auto timed = times.time(Phase::sources);
        combined_.gather(grid, f, g, dummies_);
        if (dummies_.x.empty()) return;
        const auto timed_wall = times.time(Phase::wall_pressure);
        combined_.extrapolate_wall_pressure(kernel, eos, wall_pressure_, dummies_, dummy_volume_);
    }

    // The views of a pass over the lists, for fluid f (in the cell order of `fluid_cells`, the lists'
    // build) with ghosts g. state_moved: f is the state a step ends in, so the combined block, if any,
    // now lags it (a measurement that needs it gathers it again).
    template <class Kernel>
    void gather_listed(const CellGrid<Dim>& grid, const FluidParticles<Dim>& f, const Ghosts<Dim>& g,
                       const CellRanges<Dim>& fluid_cells, const Kernel& kernel, const Tait& eos, PhaseTimes& times,
                       bool state_moved) {
        if (state_moved) combined_.mark_stale();
        const auto timed = times.time(Phase::sources);
        listed_.gather(grid, f, g, dummies_);
        if (dummies_.x.empty()) return;
        const auto timed_wall = times.time(Phase::wall_pressure);
        listed_.extrapolate_wall_pressure(kernel, eos, wall_pressure_, fluid_cells, dummies_, dummy_volume_);
    }

    // The velocities of fluid f and ghosts g again, neither having moved since the last gather.
    void copy_velocities(const FluidParticles<Dim>& f, const Ghosts<Dim>& g) {
        if (over_lists_) listed_.copy_ghost_velocities(g);  // what a body force reads over lists
        combined_.copy_velocities(f, g);
    }

    // The combined block; it refuses while it lags the state (combined_stale()).
    const SourceBlock<Dim>& combined() const { return combined_.block(); }
    const CellList<Dim>& combined_cells() const { return combined_.cells(); }
    bool combined_stale() const { return combined_.stale(); }
    Neighbourhood<Dim> combined_neighbourhood(const WallParticles<Dim>& walls, const CellList<Dim>& wall_cells) const {
        return neighbourhood_of(combined_.block(), combined_.cells(), walls, wall_cells);
    }

    // What a rate pass over the lists reads (ListedSources::neighbourhood).
    ListedNeighbourhood<Dim> listed_neighbourhood(const VerletLists<Dim>& lists, const WallParticles<Dim>& walls,
                                                  const CellList<Dim>& wall_cells) const {
        return listed_.neighbourhood(lists, walls, wall_cells);
    }

    // What a body force reads: every ghost and dummy, and the Type I walls. Over the lists the pass's
    // block of ghosts and dummies: in each cell the combined block's order, so the same sums.
    Neighbourhood<Dim> body_neighbourhood(const WallParticles<Dim>& walls, const CellList<Dim>& wall_cells) const {
        if (over_lists_) return listed_.boundary_neighbourhood(walls, wall_cells);
        return combined_neighbourhood(walls, wall_cells);
    }

    // The listed block holds the dummies' fields and the on-face sources: the lists' pass gathered it,
    // and nothing the combined block since.
    bool dummies_listed() const { return over_lists_ && combined_.stale(); }

    // What on-face sensors read: the combined block, or the listed pass's fluid view (which must be
    // fluid f's, over `fluid_cells`) and its block of ghosts and dummies: the same sources.
    FaceSources<Dim> face_sources(const FluidParticles<Dim>& f, const CellRanges<Dim>& fluid_cells) const {
        if (!dummies_listed()) return {{view_of(combined_.block())}, {combined_.cells().ranges()}, 1};
        if (listed_.fluid_view().x != f.x.data()) throw std::logic_error("the listed sources lag the state: refresh() it first");
        return listed_.face_sources(fluid_cells);
    }

    // The dummies (empty without), their volume V_w [m^Dim], the block holding their density and
    // pressure, and dummy w's slot in it.
    const WallParticles<Dim>& dummies() const { return dummies_; }
    Real dummy_volume() const { return dummy_volume_; }
    const SourceBlock<Dim>& dummy_block() const { return dummies_listed() ? listed_.block() : combined_.block(); }
    Index dummy_slot(Index w) const { return dummies_listed() ? listed_.dummy_slot(w) : combined_.dummy_slot(w); }

private:
    WallParticles<Dim> dummies_;  // fixed
    Real dummy_volume_;
    bool over_lists_;
    WallPressureAdami2012<Dim> wall_pressure_{};
    SourceAssembly<Dim> combined_;
    ListedSources<Dim> listed_;
};

}  // namespace surge
