// SPDX-License-Identifier: BSD-3-Clause
// One WCSPH simulation: state, neighbour structures and the time step, one of three schemes
// (dt from the limits at time n):
//
// predictor_corrector (Monaghan 1989; the SPHysics scheme), for phi = x, v, rho:
//   phi^{n+1/2} = phi^n + dt/2 F(phi^n)             (x moves with the XSPH velocity)
//   phi^{n+1}   = phi^n + dt   F(phi^{n+1/2})
// Algebraically the explicit midpoint rule: on an undamped oscillation of frequency w it
// amplifies the energy by 1 + (w dt)^4 / 4 per step, so without dissipation (the paper's
// baseline has only nu = 1e-6) acoustic modes grow (see stability/README.md).
//
// verlet (kick-drift-kick Stormer-Verlet; Verlet 1967, Hairer, Lubich & Wanner 2003 sec. I.1.4),
// with the continuity density drifted with the positions, as the summation density it stands for
// would be (d rho/dt = D(x, v) is the time derivative of sum_j m_j W_ij):
//   v^{n+1/2} = v^n + dt/2 a(x^n, rho^n)
//   x^{n+1/2} = x^n + dt/2 v^{n+1/2},  rho^{n+1/2} = rho^n + dt/2 D^n   (the half state)
//   x^{n+1}   = x^n + dt v^{n+1/2},    rho^{n+1}   = rho^n + dt D(x^{n+1/2}, v^{n+1/2})
//   v^{n+1}   = v^{n+1/2} + dt/2 a(x^{n+1}, rho^{n+1})
// Symplectic for the acoustic pair (rho, v): oscillations keep their energy for w dt < 2. The
// velocity-dependent terms (viscosity, XSPH) in a(x^{n+1}, ...) see v^{n+1/2}.
//
// two_step_verlet (Verlet 1967, DualSPHysics' default), one rate evaluation per step where the two
// above take two (solver/two_step_verlet.hpp):
//   x^{n+1} = x^n + dt_n (v^n + dv_XSPH^n) + dt_n^2/2 a^n
//   phi^{n+1} = phi^{n-1} + (dt_{n-1} + dt_n) F(phi^n)     for phi = v, rho
// with the first-order phi^{n+1} = phi^n + dt_n F(phi^n) on the first step and every N-th.
//
// Neighbours: by the cell lists at every pass, the fluid sorted into cell order each step; or by
// Verlet lists with a skin ([neighbours] search = "verlet_lists", solver/verlet_lists.hpp), the fluid
// sorted only when they are built again.
//
// p = p(rho) from the equation of state after each density update. An optional density filter
// (solver/density_reinitialisation.hpp) replaces rho every N steps, after the positions of the step
// are final and before the rates of the new state are evaluated. Optional particle shifting
// (solver/particle_shifting.hpp) moves the fluid at the start of each step, from the sources of the
// refreshed state; the step then starts from the shifted positions with the rates evaluated before.
#pragma once

#include <omp.h>

#include <optional>
#include <stdexcept>
#include <vector>

#include "boundaries/mirror_ghosts.hpp"
#include "integrate/time_scheme.hpp"
#include "integrate/time_step.hpp"
#include "neighbours/neighbour_search.hpp"
#include "solver/concentration_sums.hpp"
#include "solver/density_reinitialisation.hpp"
#include "solver/escape_check.hpp"
#include "solver/initial_state.hpp"
#include "solver/phase_times.hpp"
#include "solver/rate_pass.hpp"
#include "solver/state_sources.hpp"
#include "solver/state_updates.hpp"
#include "solver/step_corrections.hpp"
#include "solver/two_step_verlet.hpp"
#include "solver/verlet_lists.hpp"

namespace surge {

template <class PhysicsT>
class Simulation {
public:
    static constexpr int Dim = PhysicsT::dim;

    Simulation(const PhysicsT& phys, InitialState<Dim> init, GhostMaker<Dim> ghosts, TimeStepLimits limits,
               TimeSchemeChoice scheme = {}, StepCorrections corrections = {}, NeighbourChoice neighbours = {})
        : scheme_(scheme.kind), euler_every_(scheme.euler_every), density_filter_(corrections.density_filter),
          shifting_(corrections.shifting ? std::optional<ShiftingPass<Dim>>(ShiftingPass<Dim>{*corrections.shifting, {}, {}}) : std::nullopt),
          pairwise_(neighbours.pairs == PairEvaluation::once ? std::optional<PairwiseRates<PhysicsT>>(std::in_place) : std::nullopt),
          phys_(phys), fluid_(std::move(init.fluid)), bodies_(std::move(init.bodies)), walls_(std::move(init.walls)),
          ghost_maker_(std::move(ghosts)), limits_(limits),
          sources_(std::move(init.dummies), init.dummy_volume, phys.gravity, neighbours.search == NeighbourSearch::verlet_lists) {
        const Real support = phys_.kernel.support_radius();
        if (neighbours.search == NeighbourSearch::verlet_lists)
            lists_.emplace(support, neighbours.skin * support, neighbours.pairs == PairEvaluation::once);
        // Cells for the lists' radius: a search of radius 2h over a list built skin / 2 ago still finds all.
        grid_ = CellGrid<Dim>::covering(init.domain.lo, init.domain.hi, lists_ ? lists_->list_radius() : support);
        // Wall particles never move: sort them into cell order once.
        wall_cells_.build(grid_, walls_.x);
        WallParticles<Dim> sorted;
        for (Index k : wall_cells_.order()) {
            sorted.x.push_back(walls_.x[k]);
            sorted.body.push_back(walls_.body[k]);
        }
        walls_ = std::move(sorted);
        wall_cells_.build(grid_, walls_.x);
        for (Index i = 0; i < fluid_.size(); ++i) fluid_.p[i] = phys_.eos.pressure(fluid_.rho[i]);
        if (scheme_ == TimeScheme::two_step_verlet) history_ = TwoStepHistory<Dim>{fluid_.v, fluid_.rho, 0.0};
        sort_fluid();
    }

    // Rates at the current state. Also builds this state's ghosts and source block, which measurements
    // read, so the run loop calls it before sampling; step() then reuses it.
    void refresh() {
        if (fresh_) return;
        evaluate(fluid_, rates_n_);
        fresh_ = true;
    }

    // Advances one step; returns the dt taken.
    Real step() {
        refresh();
        bounds_ = time_step_bounds(limits_, extremes(fluid_, rates_n_));
        const Real dt = bounds_.dt();
        if (shifting_) shift_particles(dt);
        switch (scheme_) {
            case TimeScheme::verlet: verlet_step(dt); break;
            case TimeScheme::two_step_verlet: two_step_verlet_step(dt); break;
            case TimeScheme::predictor_corrector: predictor_corrector_step(dt); break;
        }
        time_ += dt;
        ++steps_;
        return dt;
    }

    // Keeps the fluid arrays in cell order, so neighbour loops read memory in sequence;
    // fluid_cells() then indexes the fluid arrays directly. Verlet lists keep the order of their build.
    void sort_fluid() {
        if (lists_ && lists_->valid()) return;
        const auto timed = times_.time(Phase::sort);
        fluid_cells_.build(grid_, fluid_.x);
        fluid_.permute(fluid_cells_.order());
        if (history_) history_->permute(fluid_cells_.order());
        fluid_cells_.adopt_sorted();
    }

    // Drops the particles with keep[i] false (splashes that left an open tank).
    void remove_particles(const std::vector<char>& keep) {
        fluid_.keep_only(keep);
        if (history_) history_->keep_only(keep);
        if (lists_) lists_->invalidate();
        sort_fluid();
        fresh_ = false;
    }

    // The state a checkpoint holds (io/archive.hpp), enough for the next step to be the one the
    // uninterrupted run takes. The rates are kept when the state has them (Verlet's a^{n+1} was
    // evaluated with v^{n+1/2}, which is gone), and so is the two-step Verlet's step before; ghosts,
    // sources and cell lists are rebuilt from the positions, as a step builds them.
    template <class A>
    void archive(A& a) {
        a(time_, steps_, fresh_, bounds_, fluid_);
        if (fresh_) a(rates_n_);
        if (history_) a(*history_);
        if (lists_) a(*lists_);
        if constexpr (A::reading) rebuild_neighbours();
    }

    // Takes a state computed elsewhere (the device pipeline), in cell order, with the rates of that
    // state, and rebuilds what measurements read of it, as a checkpoint's state is rebuilt.
    void adopt(FluidParticles<Dim> f, std::vector<FluidRates<Dim>> rates, Real t, long steps, const TimeStepBounds& b) {
        fluid_ = std::move(f);
        rates_n_ = std::move(rates);
        time_ = t;
        steps_ = steps;
        bounds_ = b;
        fresh_ = true;
        rebuild_neighbours();
    }

    // How many particles the run loop's guard must look at (solver/escape_check.hpp).
    long count_flagged(const ParticleGuard<Dim>& g) const { return surge::count_flagged(g, fluid_); }

    const PhysicsT& physics() const { return phys_; }
    const FluidParticles<Dim>& fluid() const { return fluid_; }
    const CellList<Dim>& fluid_cells() const { return fluid_cells_; }
    const WallParticles<Dim>& walls() const { return walls_; }
    // Adami wall dummies (empty without), the block holding their pressure and density of the refreshed
    // state, and dummy w's slot in it (solver/state_sources.hpp).
    const WallParticles<Dim>& dummies() const { return sources_.dummies(); }
    const SourceBlock<Dim>& dummy_block() const { return sources_.dummy_block(); }
    Index dummy_slot(Index w) const { return sources_.dummy_slot(w); }
    Real dummy_volume() const { return sources_.dummy_volume(); }  // V_w of each dummy [m^Dim]
    const CellGrid<Dim>& grid() const { return grid_; }
    const TimeStepBounds& last_bounds() const { return bounds_; }
    Real time() const { return time_; }
    long steps() const { return steps_; }
    bool fresh() const { return fresh_; }  // rates(), sources() and ghosts belong to the current state
    Index ghost_count() const { return ghosts_.size(); }
    const VerletLists<Dim>* verlet_lists() const { return lists_ ? &*lists_ : nullptr; }  // null: cells
    // Rates, ghosts and sources of the current state (valid after refresh(); over Verlet lists without
    // wall dummies the sources only after ensure_sources()).
    const std::vector<FluidRates<Dim>>& rates() const { return rates_n_; }
    const SourceBlock<Dim>& sources() const { return sources_.combined(); }
    const CellList<Dim>& source_cells() const { return sources_.combined_cells(); }
    // What a body force and on-face sensors read of the refreshed state (solver/state_sources.hpp).
    Neighbourhood<Dim> body_neighbourhood() const { return sources_.body_neighbourhood(walls_, wall_cells_); }
    FaceSources<Dim> face_sources() const {
        if (!fresh_ && sources_.dummies_listed()) throw std::logic_error("the listed sources lag the state: refresh() it first");
        return sources_.face_sources(fluid_, fluid_cells_.ranges());
    }
    // The combined block of the refreshed state, for the measurements that read it (the neighbour
    // count), gathered when the pass skipped it.
    void ensure_sources() { if (sources_.combined_stale()) gather_sources(fluid_); }
    const CellList<Dim>& wall_cells() const { return wall_cells_; }
    PhaseTimes& phase_times() { return times_; }
    const std::vector<SolidBody<Dim>>& bodies() const { return bodies_; }

    const TimeStepLimits& limits() const { return limits_; }
    const GhostMaker<Dim>& ghost_maker() const { return ghost_maker_; }
    TimeScheme scheme() const { return scheme_; }
    const std::optional<ShepardDensityFilter>& density_filter() const { return density_filter_; }

private:
    // The fluid's cell list from its positions (already in cell order), and, for a fresh state, its
    // ghosts and sources.
    void rebuild_neighbours() {
        if (lists_ && lists_->valid()) {
            // The fluid is in the cell order of the lists' build, and its cell list is that build's.
            fluid_cells_.build(grid_, lists_->built_at());
            lists_->rebuild(fluid_cells_.ranges(), bodies_, listed_walls());
        } else {
            fluid_cells_.build(grid_, fluid_.x);
        }
        if (!fresh_) return;
        if (lists_ && lists_->valid()) {
            listed_sources(fluid_);  // the blocks the state's last pass left, which shifting reads
        } else {
            make_ghosts(fluid_);
            gather_sources(fluid_);
        }
    }

    void predictor_corrector_step(Real dt) {
        half_ = fluid_;
        {
            const auto timed = times_.time(Phase::integrate);
            advance(phys_.eos, fluid_, fluid_, rates_n_, 0.5 * dt, half_);
        }
        evaluate(half_, rates_half_);
        {
            const auto timed = times_.time(Phase::integrate);
            advance(phys_.eos, fluid_, half_, rates_half_, dt, fluid_);
        }
        sort_fluid();
        if (filter_due()) reinitialise_density();
        fresh_ = false;
    }

    void verlet_step(Real dt) {
        half_ = fluid_;
        {
            const auto timed = times_.time(Phase::integrate);
            kick(half_, rates_n_, 0.5 * dt);
            drift(phys_.eos, fluid_, half_, rates_n_, 0.5 * dt, half_);
        }
        evaluate<RatesOf::density>(half_, rates_half_);  // the drift below reads no more
        {
            const auto timed = times_.time(Phase::integrate);
            drift(phys_.eos, fluid_, half_, rates_half_, dt, fluid_);
            fluid_.v = half_.v;
        }
        sort_fluid();
        if (filter_due()) reinitialise_density();
        evaluate(fluid_, rates_n_);  // a^{n+1}: the next step's first kick reuses it
        {
            const auto timed = times_.time(Phase::integrate);
            kick(fluid_, rates_n_, 0.5 * dt);
        }
        // Measurements read the sources: give them (and the ghosts) v^{n+1}. The positions have not
        // moved since evaluate(), so the ghosts and the cell order stand; only velocities change.
        {
            const auto timed = times_.time(Phase::ghosts);
            ghost_maker_.update_velocities(fluid_, ghosts_);
        }
        const auto timed = times_.time(Phase::sources);
        sources_.copy_velocities(fluid_, ghosts_);
        fresh_ = true;
    }

    void two_step_verlet_step(Real dt) {
        {
            const auto timed = times_.time(Phase::integrate);
            two_step_update(phys_.eos, fluid_, *history_, rates_n_, dt, steps_ % euler_every_ == 0);
        }
        sort_fluid();
        if (filter_due()) reinitialise_density();
        fresh_ = false;
    }

    // The fluid shifted from the refreshed state's sources (the combined block, or the lists' rows and
    // their ghost + dummy block); a^n stays the rate evaluated before the shift, which is at most max_shift.
    void shift_particles(Real dt) {
        const FaceSources<Dim> sources = face_sources();  // refuses sources that lag the state
        const auto timed = times_.time(Phase::shifting);
        if (sources_.dummies_listed())  // over the lists, which the state's last pass read
            shifting_->apply(phys_.kernel, fluid_, sources_.listed_neighbourhood(*lists_, walls_, wall_cells_), lists_->half(), dt);
        else
            shifting_->apply(phys_.kernel, fluid_, sources, dt);
    }

    // The step being taken is the filter's N-th.
    bool filter_due() const { return density_filter_ && (steps_ + 1) % density_filter_->every == 0; }

    // rho from the filter, at the current positions (their ghosts and sources built first).
    void reinitialise_density() {
        make_ghosts(fluid_);
        gather_sources(fluid_);
        const auto timed = times_.time(Phase::filter);
        density_filter_->apply(phys_.kernel, phys_.eos, fluid_, sources_.combined_neighbourhood(walls_, wall_cells_), filtered_rho_);
    }

    // Rates of every fluid particle of state f (What = density: d rho/dt and XSPH only).
    template <RatesOf What = RatesOf::all>
    void evaluate(const FluidParticles<Dim>& f, std::vector<FluidRates<Dim>>& rates) {
        if (lists_) return evaluate_listed<What>(f, rates);
        make_ghosts(f);
        gather_sources(f);
        const auto timed = times_.time(Phase::pairs);
        rate_pass<What>(phys_, f, sources_.combined_neighbourhood(walls_, wall_cells_), sources_.combined_cells().order(),
                        pairwise_ ? &*pairwise_ : nullptr, rates);
    }

    // The same over Verlet lists. f is fluid_ or half_, which a new build sorts (with what follows the fluid's order).
    template <RatesOf What>
    void evaluate_listed(const FluidParticles<Dim>& f, std::vector<FluidRates<Dim>>& rates) {
        ensure_lists(f);
        listed_sources(f);
        const auto timed = times_.time(Phase::pairs);
        rate_pass<What>(phys_, f, sources_.listed_neighbourhood(*lists_, walls_, wall_cells_), pairwise_ ? &*pairwise_ : nullptr, rates);
    }

    // The ghosts of f and the listed views of a pass over the lists, which hold for f.
    void listed_sources(const FluidParticles<Dim>& f) {
        if (ghost_maker_.reach < lists_->wall_clearance()) {
            // The lists hold for f: the particles not near the walls at their build are out of the ghosts' reach.
            const auto timed = times_.time(Phase::ghosts);
            ghost_maker_.make_from(f, lists_->near_wall_particles(), ghosts_, ghost_parts_);
        } else {
            make_ghosts(f);
        }
        // The pass does not read the combined block: the dummies' pressure comes from the fluid view, and
        // on-face sensors read both views (face_sources()). A measurement that needs the combined block
        // gathers it for the state a step ends in (ensure_sources()).
        sources_.gather_listed(grid_, f, ghosts_, fluid_cells_.ranges(), phys_.kernel, phys_.eos, times_, &f == &fluid_);
    }

    // Builds the lists again when f has moved too far from their build: the fluid (and the half state,
    // the two-step history and the rates, which share its order) sorted into cell order of f first.
    void ensure_lists(const FluidParticles<Dim>& f) {
        if (lists_->hold_for(f.x)) return;
        const auto timed = times_.time(Phase::lists);
        const bool in_half = &f == &half_;
        fluid_cells_.build(grid_, f.x);
        const std::vector<Index>& order = fluid_cells_.order();
        fluid_.permute(order);
        if (in_half) half_.permute(order);
        if (history_) history_->permute(order);
        if (rates_n_.size() == order.size()) reorder(rates_n_, order);
        fluid_cells_.adopt_sorted();
        lists_->build(f.x, fluid_cells_.ranges(), bodies_, listed_walls());
    }

    // The Type I wall particles for the lists' wall rows: within the reach of their force.
    ListedWalls<Dim> listed_walls() const { return {walls_.x.data(), wall_cells_.ranges(), phys_.wall_force.r0}; }

    void make_ghosts(const FluidParticles<Dim>& f) {
        const auto timed = times_.time(Phase::ghosts);
        ghost_maker_.make(f, ghosts_, ghost_parts_);
    }

    // Fluid, ghosts and wall dummies, copied in cell order into the combined block.
    void gather_sources(const FluidParticles<Dim>& f) { sources_.gather_combined(grid_, f, ghosts_, phys_.kernel, phys_.eos, times_); }

    TimeScheme scheme_;
    int euler_every_;
    std::optional<ShepardDensityFilter> density_filter_;
    std::optional<ShiftingPass<Dim>> shifting_;
    std::optional<PairwiseRates<PhysicsT>> pairwise_;  // set: each fluid pair evaluated once
    std::optional<VerletLists<Dim>> lists_;            // set: [neighbours] search = "verlet_lists"
    PhysicsT phys_;
    FluidParticles<Dim> fluid_;
    FluidParticles<Dim> half_;
    std::vector<SolidBody<Dim>> bodies_;
    WallParticles<Dim> walls_;
    GhostMaker<Dim> ghost_maker_;
    TimeStepLimits limits_;
    TimeStepBounds bounds_{};
    CellGrid<Dim> grid_{};
    CellList<Dim> fluid_cells_;
    CellList<Dim> wall_cells_;
    Ghosts<Dim> ghosts_;
    std::vector<Ghosts<Dim>> ghost_parts_;  // per-chunk scratch of make_ghosts
    StateSources<Dim> sources_;  // the ghosts' and dummies' blocks of the current state
    std::vector<FluidRates<Dim>> rates_n_;
    std::vector<FluidRates<Dim>> rates_half_;
    std::optional<TwoStepHistory<Dim>> history_;  // two_step_verlet only: v, rho and dt of the step before
    std::vector<Real> filtered_rho_;
    PhaseTimes times_;
    Real time_ = 0;
    long steps_ = 0;
    bool fresh_ = false;
};

}  // namespace surge
