// SPDX-License-Identifier: BSD-3-Clause
// One WCSPH simulation: state, neighbour structures and the predictor-corrector step
// (Monaghan 1989; the SPHysics scheme, second order in dt):
//
//   F^n = F(x^n, v^n, rho^n),                       dt from the limits at time n
//   phi^{n+1/2} = phi^n + dt/2 F^n                  (x moves with the XSPH velocity)
//   phi^{n+1}   = phi^n + dt   F(phi^{n+1/2})
//
// with p = p(rho) from the equation of state after each density update.
#pragma once

#include <omp.h>

#include <vector>

#include "boundaries/mirror_ghosts.hpp"
#include "integrate/time_step.hpp"
#include "solver/fluid_rates.hpp"
#include "solver/initial_state.hpp"

namespace surge {

template <class PhysicsT>
class Simulation {
public:
    static constexpr int Dim = PhysicsT::dim;

    Simulation(const PhysicsT& phys, InitialState<Dim> init, GhostMaker<Dim> ghosts, TimeStepLimits limits)
        : phys_(phys), fluid_(std::move(init.fluid)), bodies_(std::move(init.bodies)), walls_(std::move(init.walls)),
          ghost_maker_(std::move(ghosts)), limits_(limits) {
        grid_ = CellGrid<Dim>::covering(init.domain.lo, init.domain.hi, phys_.kernel.support_radius());
        // Wall particles never move: sort them into cell order once.
        wall_cells_.build(grid_, walls_.x);
        WallParticles<Dim> sorted;
        for (Index k : wall_cells_.order()) {
            sorted.x.push_back(walls_.x[k]);
            sorted.body.push_back(walls_.body[k]);
        }
        walls_ = std::move(sorted);
        wall_cells_.build(grid_, walls_.x);
        update_pressure(fluid_);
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
        bounds_ = time_step_bounds(limits_, max_speed(fluid_), max_accel(rates_n_));
        const Real dt = bounds_.dt();
        half_ = fluid_;
        advance(fluid_, fluid_, rates_n_, 0.5 * dt, half_);
        evaluate(half_, rates_half_);
        advance(fluid_, half_, rates_half_, dt, fluid_);
        time_ += dt;
        ++steps_;
        sort_fluid();
        fresh_ = false;
        return dt;
    }

    // Keeps the fluid arrays in cell order, so neighbour loops read memory in sequence;
    // fluid_cells() then indexes the fluid arrays directly.
    void sort_fluid() {
        fluid_cells_.build(grid_, fluid_.x);
        fluid_.permute(fluid_cells_.order());
        fluid_cells_.build(grid_, fluid_.x);
    }

    // Drops the particles with keep[i] false (splashes that left an open tank).
    void remove_particles(const std::vector<char>& keep) {
        fluid_.keep_only(keep);
        sort_fluid();
        fresh_ = false;
    }

    const PhysicsT& physics() const { return phys_; }
    const FluidParticles<Dim>& fluid() const { return fluid_; }
    const CellList<Dim>& fluid_cells() const { return fluid_cells_; }
    const WallParticles<Dim>& walls() const { return walls_; }
    const CellGrid<Dim>& grid() const { return grid_; }
    const TimeStepBounds& last_bounds() const { return bounds_; }
    Real time() const { return time_; }
    long steps() const { return steps_; }
    Index ghost_count() const { return ghosts_.size(); }
    // Rates, ghosts and sources of the current state (valid after refresh()).
    const std::vector<FluidRates<Dim>>& rates() const { return rates_n_; }
    const SourceBlock<Dim>& sources() const { return sources_; }
    const CellList<Dim>& source_cells() const { return source_cells_; }
    const CellList<Dim>& wall_cells() const { return wall_cells_; }
    const std::vector<SolidBody<Dim>>& bodies() const { return bodies_; }

private:
    // Rates of every fluid particle of state f.
    void evaluate(const FluidParticles<Dim>& f, std::vector<FluidRates<Dim>>& rates) {
        ghost_maker_.make(f, ghosts_);
        gather_sources(f);
        const Neighbourhood<Dim> nb{sources_, source_cells_, walls_, wall_cells_};
        const Index n = f.size();
        rates.resize(n);
        const PhysicsT& phys = phys_;
#pragma omp parallel for schedule(static)
        for (Index i = 0; i < n; ++i) {
            rates[i] = fluid_rates(phys, particle_ref(f, i), nb);
        }
    }

    // Fluid and ghosts, copied in cell order into the source block.
    void gather_sources(const FluidParticles<Dim>& f) {
        const Index nf = f.size();
        const Index n = nf + ghosts_.size();
        all_x_.resize(n);
        std::copy(f.x.begin(), f.x.end(), all_x_.begin());
        std::copy(ghosts_.x.begin(), ghosts_.x.end(), all_x_.begin() + nf);
        source_cells_.build(grid_, all_x_);
        sources_.resize(n);
        const auto& order = source_cells_.order();
#pragma omp parallel for schedule(static)
        for (Index k = 0; k < n; ++k) {
            const Index s = order[k];
            const bool ghost = s >= nf;
            const Index i = ghost ? ghosts_.source[s - nf] : s;
            sources_.x[k] = all_x_[s];
            sources_.v[k] = ghost ? ghosts_.v[s - nf] : f.v[i];
            sources_.rho[k] = f.rho[i];
            sources_.p[k] = f.p[i];
            sources_.m[k] = f.m[i];
            sources_.p_rho2[k] = f.p[i] / (f.rho[i] * f.rho[i]);
            sources_.body[k] = ghost ? ghosts_.body[s - nf] : -1;
        }
    }

    // out = base + dt F, with F the rates evaluated at state `at`: positions move with at's velocity
    // plus its XSPH correction. out may be base (each particle reads before it writes).
    void advance(const FluidParticles<Dim>& base, const FluidParticles<Dim>& at,
                 const std::vector<FluidRates<Dim>>& rates, Real dt, FluidParticles<Dim>& out) const {
        const Index n = base.size();
#pragma omp parallel for schedule(static)
        for (Index i = 0; i < n; ++i) {
            out.x[i] = base.x[i] + dt * (at.v[i] + rates[i].xsph_dv);
            out.v[i] = base.v[i] + dt * rates[i].dv_dt;
            const Real rho = base.rho[i] + dt * rates[i].drho_dt;
            out.free_surface[i] = phys_.eos.is_free_surface(rho);
            out.rho[i] = phys_.eos.free_surface_density(rho);
            out.p[i] = phys_.eos.pressure(out.rho[i]);
        }
    }

    void update_pressure(FluidParticles<Dim>& f) const {
        for (Index i = 0; i < f.size(); ++i) f.p[i] = phys_.eos.pressure(f.rho[i]);
    }

    static Real max_speed(const FluidParticles<Dim>& f) {
        Real m = 0;
#pragma omp parallel for reduction(max : m)
        for (Index i = 0; i < f.size(); ++i) m = std::max(m, f.v[i].norm());
        return m;
    }

    static Real max_accel(const std::vector<FluidRates<Dim>>& r) {
        Real m = 0;
        const Index n = static_cast<Index>(r.size());
#pragma omp parallel for reduction(max : m)
        for (Index i = 0; i < n; ++i) m = std::max(m, r[i].dv_dt.norm());
        return m;
    }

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
    CellList<Dim> source_cells_;
    CellList<Dim> wall_cells_;
    Ghosts<Dim> ghosts_;
    SourceBlock<Dim> sources_;
    std::vector<Vec<Dim>> all_x_;
    std::vector<FluidRates<Dim>> rates_n_;
    std::vector<FluidRates<Dim>> rates_half_;
    Real time_ = 0;
    long steps_ = 0;
    bool fresh_ = false;
};

}  // namespace surge
