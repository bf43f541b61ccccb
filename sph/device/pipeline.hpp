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
#include "boundaries/wall_pressure_adami.hpp"
#include "device/device_sampler.hpp"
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
    struct StateView {
        const Vec<Dim>* x;
        const Vec<Dim>* v;
        const Real* rho;
        const Real* p;
        const Real* m;
    };
    // From a host simulation as built for the scene: its physics, grid, sorted walls and mirror planes.
    explicit Pipeline(const Simulation<PhysicsT>& host)
        : scheme_(host.scheme()), filter_(host.density_filter()), phys_(host.physics()), grid_(host.grid()),
          ghosts_(host.ghost_maker()),
          nd_(static_cast<Index>(host.dummies().x.size())), dummy_volume_(host.dummy_volume()) {
        Backend::upload(dummy_x_, host.dummies().x);
        Backend::upload(dummy_body_, host.dummies().body);
        dummy_slot_.resize(host.dummies().x.size());
        wall_pressure_.gravity = phys_.gravity;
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
        const Real* rho = Backend::data(s_.rho);
        return Backend::reduce(n_, 0L, SURGE_LAMBDA(Index i) { return long(d.flagged(x[i], rho[i])); },
                               SURGE_LAMBDA(long a, long b) { return a + b; }, ws_);
    }

    void sample(const SamplePlan<Dim>& plan, std::vector<double>& out) override {
        // Timed by the run loop as measurements, its source refresh included.
        refresh();
        current_sources();
        const FluidView<Dim> f{Backend::data(s_.x), Backend::data(s_.v), Backend::data(s_.rho), Backend::data(s_.p),
                               Backend::data(s_.m), n_, fluid_cells_.ranges};
        const Neighbourhood<Dim> nb{source_view(), src_cells_.ranges, Backend::data(wall_x_), wall_cells_};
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
        const Neighbourhood<Dim> nb{source_view(), src_cells_.ranges, Backend::data(wall_x_), wall_cells_};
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
        const Neighbourhood<Dim> nb{source_view(), src_cells_.ranges, Backend::data(wall_x_), wall_cells_};
        const PhysicsT phys = phys_;
        Backend::for_each(n_, SURGE_LAMBDA(Index i) {
            out[i] = in_real(fluid_rates<PhysicsT, What, T>(phys, particle_ref(s.x[i], s.v[i], s.rho[i], s.p[i]), nb));
        });
    }

    // Fluid and ghosts, sorted by cell into the source block.
    void gather_sources(StateView s) {
        const auto timed = phase(Phase::sources);
        const Index nf = n_, ng = ghosts_.size, ns = n_ + ghosts_.size + nd_;
        all_x_.resize(ns);
        Vec<Dim>* all_x = Backend::data(all_x_);
        const Vec<Dim>* gx = Backend::data(ghosts_.x);
        const Vec<Dim>* dx = Backend::data(dummy_x_);
        Backend::for_each(ns, SURGE_LAMBDA(Index k) { all_x[k] = k < nf ? s.x[k] : k < nf + ng ? gx[k - nf] : dx[k - nf - ng]; });
        src_cells_.build(grid_, all_x, ns);
        if (nd_ > 0) {
            const Index* order = Backend::data(src_cells_.order);
            Index* slot = Backend::data(dummy_slot_);
            Backend::for_each(ns, SURGE_LAMBDA(Index k) {
                if (order[k] >= nf + ng) slot[order[k] - nf - ng] = k;
            });
        }
        copy_source_fields(s);
    }

    // The source block's fields from state s and the ghosts, in the order the last gather found.
    void copy_source_fields(StateView s) {
        const Index nf = n_, ng = ghosts_.size, ns = n_ + ghosts_.size + nd_;
        resize_sources(ns);
        const Index* dbody = Backend::data(dummy_body_);
        const Vec<Dim>* all_x = Backend::data(all_x_);
        const Index* order = Backend::data(src_cells_.order);
        const Vec<Dim>* gv = Backend::data(ghosts_.v);
        const Index* gsource = Backend::data(ghosts_.source);
        const Index* gbody = Backend::data(ghosts_.body);
        Vec<Dim>* sx = Backend::data(src_x_);
        Vec<Dim>* sv = Backend::data(src_v_);
        Real* srho = Backend::data(src_rho_);
        Real* sp = Backend::data(src_p_);
        Real* sm = Backend::data(src_m_);
        Real* sp_rho2 = Backend::data(src_p_rho2_);
        Index* sbody = Backend::data(src_body_);
        Backend::for_each(ns, SURGE_LAMBDA(Index k) {
            const Index from = order[k];
            if (from >= nf + ng) {  // a wall dummy: rho, p, m are extrapolated below
                sx[k] = all_x[from];
                sv[k] = Vec<Dim>::Zero();
                sbody[k] = dbody[from - nf - ng];
                return;
            }
            const bool ghost = from >= nf;
            const Index i = ghost ? gsource[from - nf] : from;
            sx[k] = all_x[from];
            sv[k] = ghost ? gv[from - nf] : s.v[i];
            srho[k] = s.rho[i];
            sp[k] = s.p[i];
            sm[k] = s.m[i];
            sp_rho2[k] = s.p[i] / (s.rho[i] * s.rho[i]);
            sbody[k] = ghost ? gbody[from - nf] : -1;
        });
        if (nd_ > 0) extrapolate_wall_pressure();
    }

    // Adami et al. 2012: each dummy's pressure from the fluid around it, as the host's SourceAssembly.
    void extrapolate_wall_pressure() {
        const auto timed = phase(Phase::wall_pressure);
        const auto kernel = phys_.kernel;
        const Tait eos = phys_.eos;
        const WallPressureAdami2012<Dim> wall = wall_pressure_;
        const SourceView<Dim> src = source_view();
        const CellRanges<Dim> cells = src_cells_.ranges;
        const Vec<Dim>* dx = Backend::data(dummy_x_);
        const Index* slot = Backend::data(dummy_slot_);
        const Real V_w = dummy_volume_;
        Real* sp = Backend::data(src_p_);
        Real* srho = Backend::data(src_rho_);
        Real* sm = Backend::data(src_m_);
        Real* sp_rho2 = Backend::data(src_p_rho2_);
        Backend::for_each(nd_, SURGE_LAMBDA(Index w) {
            const DummyFields u = dummy_fields(eos, wall.pressure_at(kernel, src, cells, dx[w]), V_w);
            const Index k = slot[w];
            sp[k] = u.p;
            srho[k] = u.rho;
            sm[k] = u.m;
            sp_rho2[k] = u.p_rho2;
        });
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

    SourceView<Dim> source_view() const {
        return {Backend::data(src_x_), Backend::data(src_v_), Backend::data(src_rho_), Backend::data(src_p_),
                Backend::data(src_m_), Backend::data(src_p_rho2_), Backend::data(src_body_)};
    }

    static void resize(State& h, Index n) {
        h.x.resize(n);
        h.v.resize(n);
        h.rho.resize(n);
        h.p.resize(n);
        h.free_surface.resize(n);
    }

    void resize_sources(Index ns) {
        src_x_.resize(ns);
        src_v_.resize(ns);
        src_rho_.resize(ns);
        src_p_.resize(ns);
        src_m_.resize(ns);
        src_p_rho2_.resize(ns);
        src_body_.resize(ns);
    }

    TimeScheme scheme_;
    std::optional<ShepardDensityFilter> filter_;
    PhysicsT phys_;
    CellGrid<Dim> grid_;
    DeviceGhosts<Backend, Dim> ghosts_;
    Index nd_;            // Adami wall dummies (fixed)
    Real dummy_volume_;   // V_w [m^Dim]
    WallPressureAdami2012<Dim> wall_pressure_{};
    Buf<Vec<Dim>> dummy_x_;
    Buf<Index> dummy_body_, dummy_slot_;
    Buf<Vec<Dim>> wall_x_;
    Buf<Index> wall_body_;
    Buf<Index> wall_cell_start_;
    CellRanges<Dim> wall_cells_{};
    Buf<Box<Dim>> obstacles_;
    Index n_ = 0;
    State s_, h_;
    Buf<FluidRates<Dim>> rates_n_, rates_half_;
    Buf<Vec<Dim>> all_x_;
    Buf<Real> filtered_rho_;
    DeviceCellList<Backend, Dim> src_cells_, fluid_cells_;
    Buf<Vec<Dim>> src_x_, src_v_;
    Buf<Real> src_rho_, src_p_, src_m_, src_p_rho2_;
    Buf<Index> src_body_;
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
