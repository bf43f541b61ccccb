// SPDX-License-Identifier: BSD-3-Clause
// The time step as a device runs it: flat arrays in device memory and one launch per phase, each a
// loop over particles that calls the solver's own SURGE_HD functions (ghost images, cell coordinates,
// fluid_rates with the pair terms, kick, drift, the Tait update). Backend supplies memory, launches,
// a stable key sort, a scan and a reduction: CUDA with CUB (device/backend_cuda.cuh), or the CPU
// (device/backend_host.hpp), where the same code is checked against Simulation to the bit.
//
// Per Verlet step, as Simulation::verlet_step:
//   half.v = v + dt/2 a_n;  half.x, half.rho = x, rho + dt/2 (half.v + XSPH_n, D_n)
//   ghosts(half) (device/device_ghosts.hpp);  sources = fluid + ghosts, sorted by cell
//     (device/device_cell_list.hpp);  D_half, XSPH_half per particle
//   x, rho = x, rho + dt (half.v + XSPH_half, D_half);  v = half.v;  fluid sorted by cell
//   ghosts, sources, a_n+1 per particle;  v += dt/2 a_n+1
// T is the arithmetic of the pair terms (double, or float with positions and r_ij formed in double).
// The predictor-corrector and the Shepard filter follow Simulation's steps the same way. Physics other
// than device/device_physics.hpp's are refused (device_refusal).
#pragma once

#include <stdexcept>

#include <array>
#include <optional>
#include <limits>
#include <vector>
#include <cstdint>
#include <utility>

#include "device/device_cell_list.hpp"
#include "device/device_ghosts.hpp"
#include "device/lambda.hpp"
#include "device/step_pipeline.hpp"
#include "integrate/kick_drift.hpp"
#include "device/device_sampler.hpp"
#include "device/device_sources.hpp"
#include "device/device_updates.hpp"
#include "solver/fluid_rates.hpp"
#include "solver/simulation.hpp"

namespace surge {

template <class PhysicsT, class Backend, class T>
class Pipeline final : public StepPipeline<PhysicsT::dim> {
public:
    static constexpr int Dim = PhysicsT::dim;
    template <class U>
    using Buf = typename Backend::template Buffer<U>;

    // The fluid particles' fields, in device memory.
    struct State {
        Buf<Vec<Dim>> x, v;
        Buf<Real> rho, p, m;
        Buf<std::uint8_t> free_surface;
        Buf<std::int64_t> id;
    };
    // What a rate pass reads of a state.
    using StateView = DeviceStateView<Dim>;
    // From a host simulation as built for the scene: its physics, grid, sorted walls and mirror planes.
    explicit Pipeline(const Simulation<PhysicsT>& host)
        : scheme_(host.scheme()), filter_(host.density_filter()), phys_(host.physics()), grid_(host.grid()),
          ghosts_(host.ghost_maker()),
          sources_(host.dummies(), host.dummy_volume(), host.physics().gravity) {
        if (scheme_ == TimeScheme::two_step_verlet)
            throw std::logic_error("the device pipeline has no two-step Verlet (device_refusal should have refused it)");
        Backend::upload(wall_x_, host.walls().x);
        Backend::upload(wall_body_, host.walls().body);
        Backend::upload(wall_cell_start_, host.wall_cells().cell_start());
        wall_cells_ = host.wall_cells().ranges();
        wall_cells_.cell_start = Backend::data(wall_cell_start_);
    }

    const char* backend() const override { return Backend::name; }
    PhaseTimes& phase_times() override { return times_; }

    void load(const FluidParticles<Dim>& f, const std::vector<FluidRates<Dim>>* rates) override {
        n_ = f.size();
        Backend::upload(s_.x, f.x);
        Backend::upload(s_.v, f.v);
        Backend::upload(s_.rho, f.rho);
        Backend::upload(s_.p, f.p);
        Backend::upload(s_.m, f.m);
        Backend::upload(s_.free_surface, f.free_surface);
        Backend::upload(s_.id, f.id);
        fresh_ = rates != nullptr;
        if (rates) Backend::upload(rates_n_, *rates);
        fluid_cells_.build(grid_, Backend::data(s_.x), n_);  // the state comes in cell order
        sources_of_state_ = sources_current_ = false;
    }

    void store(FluidParticles<Dim>& f, std::vector<FluidRates<Dim>>& rates) override {
        refresh();
        Backend::download(f.x, s_.x, n_);
        Backend::download(f.v, s_.v, n_);
        Backend::download(f.rho, s_.rho, n_);
        Backend::download(f.p, s_.p, n_);
        Backend::download(f.m, s_.m, n_);
        Backend::download(f.free_surface, s_.free_surface, n_);
        Backend::download(f.id, s_.id, n_);
        Backend::download(rates, rates_n_, n_);
    }

    void refresh() override {
        if (fresh_) return;
        evaluate<RatesOf::all>(view(s_), rates_n_);
        fresh_ = true;
    }

    StateExtremes extremes() override {
        refresh();
        const Vec<Dim>* v = Backend::data(s_.v);
        const FluidRates<Dim>* r = Backend::data(rates_n_);
        // max is exact in any order, so the device's tree gives the host's serial result.
        return Backend::reduce(
            n_, StateExtremes{},
            SURGE_LAMBDA(Index i) { return StateExtremes{v[i].norm(), r[i].dv_dt.norm(), r[i].wall_stiffness}; },
            SURGE_LAMBDA(const StateExtremes& a, const StateExtremes& b) {
                return StateExtremes{a.speed < b.speed ? b.speed : a.speed, a.accel < b.accel ? b.accel : a.accel,
                                     a.wall_stiffness < b.wall_stiffness ? b.wall_stiffness : a.wall_stiffness};
            },
            ws_);
    }

    long count_flagged(const ParticleGuard<Dim>& g) override {
        // The run loop's obstacles do not change during a run: uploaded on the first call.
        if (obstacles_.size() != static_cast<std::size_t>(g.n_obstacles))
            Backend::upload(obstacles_, std::vector<Box<Dim>>(g.obstacles, g.obstacles + g.n_obstacles));
        ParticleGuard<Dim> d = g;
        d.obstacles = Backend::data(obstacles_);
        const Vec<Dim>* x = Backend::data(s_.x);
        const Vec<Dim>* v = Backend::data(s_.v);
        const Real* rho = Backend::data(s_.rho);
        return Backend::reduce(n_, 0L, SURGE_LAMBDA(Index i) { return long(d.flagged(x[i], v[i], rho[i])); },
                               SURGE_LAMBDA(long a, long b) { return a + b; }, ws_);
    }

    void sample(const SamplePlan<Dim>& plan, std::vector<double>& out) override {
        // Timed by the run loop as measurements, its source refresh included.
        refresh();
        current_sources();
        const FluidView<Dim> f{Backend::data(s_.x), Backend::data(s_.v), Backend::data(s_.rho), Backend::data(s_.p),
                               Backend::data(s_.m), n_, fluid_cells_.ranges};
        const Neighbourhood<Dim> nb{source_view(), sources_.cells.ranges, Backend::data(wall_x_), wall_cells_};
        sampler_.sample(phys_, plan, f, nb, Backend::data(wall_body_), out);
        Backend::fence();
    }

    // The ghosts and source block of the current state with its current velocities, as measurements
    // (the body force) read them.
    void current_sources() {
        if (sources_current_) return;
        if (sources_of_state_) {
            ghosts_.update_velocities(Backend::data(s_.v));
            copy_source_fields(view(s_));
        } else {
            ghosts_.make(Backend::data(s_.x), Backend::data(s_.v), n_);
            gather_sources(view(s_));
        }
        sources_of_state_ = sources_current_ = true;
    }

    void step(Real dt, long step_index) override {
        refresh();
        resize(h_, n_);
        if (scheme_ == TimeScheme::verlet) verlet_step(dt);
        else predictor_corrector_step(dt);
        if (filter_ && (step_index + 1) % filter_->every == 0) reinitialise_density();
        if (scheme_ == TimeScheme::verlet) {
            evaluate<RatesOf::all>(view(s_), rates_n_);  // a^{n+1}: the next step's first kick reuses it
            const auto timed = phase(Phase::integrate);
            kick_on_device<Backend, Dim>(Backend::data(s_.v), Backend::data(rates_n_), 0.5 * dt, n_);
            sources_current_ = false;  // the ghosts and sources still carry v^{n+1/2}
            fresh_ = true;
        } else {
            fresh_ = false;
            sources_of_state_ = sources_current_ = false;
        }
    }

    // As Simulation::verlet_step, to the sort; step() evaluates a^{n+1} and kicks.
    void verlet_step(Real dt) {
        {
            const auto timed = phase(Phase::integrate);
            verlet_half_state_on_device<Backend, Dim>(phys_.eos, into(h_, true), Backend::data(rates_n_), 0.5 * dt, n_);
        }
        evaluate<RatesOf::density>(half_view(), rates_half_);  // the drift below reads no more
        {
            const auto timed = phase(Phase::integrate);
            UpdateArrays<Dim> u = into(s_, false);
            u.at_v = Backend::data(h_.v);
            advance_on_device<Backend, Dim>(phys_.eos, u, Backend::data(rates_half_), dt, n_);
            std::swap(s_.v, h_.v);
        }
        sort_fluid();
    }

    // As Simulation::predictor_corrector_step: half = state + dt/2 F(state); state += dt F(half).
    void predictor_corrector_step(Real dt) {
        {
            const auto timed = phase(Phase::integrate);
            advance_on_device<Backend, Dim>(phys_.eos, into(h_, true), Backend::data(rates_n_), 0.5 * dt, n_);
        }
        evaluate<RatesOf::all>(half_view(), rates_half_);
        {
            const auto timed = phase(Phase::integrate);
            UpdateArrays<Dim> u = into(s_, true);
            u.at_v = Backend::data(h_.v);
            advance_on_device<Backend, Dim>(phys_.eos, u, Backend::data(rates_half_), dt, n_);
        }
        sort_fluid();
    }

    // The Shepard filter (solver/density_reinitialisation.hpp) at the state's positions.
    void reinitialise_density() {
        ghosts_.make(Backend::data(s_.x), Backend::data(s_.v), n_);
        gather_sources(view(s_));
        sources_of_state_ = sources_current_ = true;
        const auto timed = phase(Phase::filter);
        const ShepardDensityFilter filter = *filter_;
        const auto kernel = phys_.kernel;
        const Tait eos = phys_.eos;
        const Neighbourhood<Dim> nb{source_view(), sources_.cells.ranges, Backend::data(wall_x_), wall_cells_};
        const StateView s = view(s_);
        filtered_rho_.resize(n_);
        Real* filtered = Backend::data(filtered_rho_);
        Backend::for_each(n_, SURGE_LAMBDA(Index i) {
            filtered[i] = filter.density(kernel, particle_ref(s.x[i], s.v[i], s.rho[i], s.p[i]), nb);
        });
        Real* rho = Backend::data(s_.rho);
        Real* p = Backend::data(s_.p);
        std::uint8_t* flag = Backend::data(s_.free_surface);
        Backend::for_each(n_, SURGE_LAMBDA(Index i) {
            const DensityUpdate u = eos.update(filtered[i]);
            flag[i] = u.free_surface;
            rho[i] = u.rho;
            p[i] = u.p;
        });
    }

    // Writes into state `to`, reading the current state (velocities too when with_v).
    UpdateArrays<Dim> into(State& to, bool with_v) {
        return {Backend::data(s_.x), Backend::data(s_.v), Backend::data(s_.rho), Backend::data(s_.v),
                Backend::data(to.x), with_v ? Backend::data(to.v) : nullptr, Backend::data(to.rho),
                Backend::data(to.p), Backend::data(to.free_surface)};
    }

    // The half state, with the masses of the state (they do not change).
    StateView half_view() {
        StateView half = view(h_);
        half.m = Backend::data(s_.m);
        return half;
    }

    template <RatesOf What>
    void evaluate(StateView s, Buf<FluidRates<Dim>>& rates) {
        sources_of_state_ = s.x == Backend::data(s_.x);
        sources_current_ = sources_of_state_;
        {
            const auto timed = phase(Phase::ghosts);
            ghosts_.make(s.x, s.v, n_);
        }
        gather_sources(s);
        const auto timed = phase(Phase::pairs);
        rates.resize(n_);
        FluidRates<Dim>* out = Backend::data(rates);
        const Neighbourhood<Dim> nb{source_view(), sources_.cells.ranges, Backend::data(wall_x_), wall_cells_};
        const PhysicsT phys = phys_;
        Backend::for_each(n_, SURGE_LAMBDA(Index i) {
            out[i] = in_real(fluid_rates<PhysicsT, What, T>(phys, particle_ref(s.x[i], s.v[i], s.rho[i], s.p[i]), nb));
        });
    }

    // Fluid, ghosts and wall dummies, sorted by cell into the source block.
    void gather_sources(StateView s) {
        const auto timed = phase(Phase::sources);
        sources_.gather(grid_, s, n_, ghosts_);
        dummy_pressure();
    }

    // The source block's fields from state s, in the order the last gather found.
    void copy_source_fields(StateView s) {
        sources_.copy_fields(s, n_, ghosts_);
        dummy_pressure();
    }

    void dummy_pressure() {
        if (sources_.nd == 0) return;
        const auto timed = phase(Phase::wall_pressure);
        sources_.extrapolate_wall_pressure(phys_.kernel, phys_.eos);
    }

    // The fluid in cell order, every field permuted alike.
    void sort_fluid() {
        const auto timed = phase(Phase::sort);
        fluid_cells_.build(grid_, Backend::data(s_.x), n_);
        permute(s_.x, scratch_vec_);
        permute(s_.v, scratch_vec_);
        permute(s_.rho, scratch_real_);
        permute(s_.p, scratch_real_);
        permute(s_.m, scratch_real_);
        permute(s_.free_surface, scratch_flag_);
        permute(s_.id, scratch_id_);
    }

    template <class U>
    void permute(Buf<U>& a, Buf<U>& scratch) {
        scratch.resize(n_);
        const Index* order = Backend::data(fluid_cells_.order);
        const U* from = Backend::data(a);
        U* to = Backend::data(scratch);
        Backend::for_each(n_, SURGE_LAMBDA(Index k) { to[k] = from[order[k]]; });
        std::swap(a, scratch);
    }

private:
    // Times a phase to its end on the device, not to the end of its launches.
    struct Fenced {
        PhaseTimes::Scope scope;
        ~Fenced() { Backend::fence(); }
    };
    Fenced phase(Phase p) { return Fenced{times_.time(p)}; }

    static StateView view(const State& s) {
        return {Backend::data(s.x), Backend::data(s.v), Backend::data(s.rho), Backend::data(s.p), Backend::data(s.m)};
    }

    SourceView<Dim> source_view() const { return sources_.view(); }

    static void resize(State& h, Index n) {
        h.x.resize(n);
        h.v.resize(n);
        h.rho.resize(n);
        h.p.resize(n);
        h.free_surface.resize(n);
    }


    TimeScheme scheme_;
    std::optional<ShepardDensityFilter> filter_;
    PhysicsT phys_;
    CellGrid<Dim> grid_;
    DeviceGhosts<Backend, Dim> ghosts_;
    DeviceSources<Backend, Dim> sources_;
    Buf<Vec<Dim>> wall_x_;
    Buf<Index> wall_body_;
    Buf<Index> wall_cell_start_;
    CellRanges<Dim> wall_cells_{};
    Buf<Box<Dim>> obstacles_;
    Index n_ = 0;
    State s_, h_;
    Buf<FluidRates<Dim>> rates_n_, rates_half_;
    Buf<Real> filtered_rho_;
    DeviceCellList<Backend, Dim> fluid_cells_;
    Buf<Vec<Dim>> scratch_vec_;
    Buf<Real> scratch_real_;
    Buf<std::uint8_t> scratch_flag_;
    Buf<std::int64_t> scratch_id_;
    DeviceSampler<Backend, Dim> sampler_;
    typename Backend::Workspace ws_;
    PhaseTimes times_;
    bool fresh_ = false;             // rates_n_ belong to the state
    bool sources_of_state_ = false;  // the ghosts and sources were made from the state's positions
    bool sources_current_ = false;   // ... and its velocities
};

}  // namespace surge
