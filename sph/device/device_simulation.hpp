// SPDX-License-Identifier: BSD-3-Clause
// A simulation whose steps run in a device pipeline (device/step_pipeline.hpp), seen by the run loop,
// the measurements and the output exactly as a Simulation is. The state stays on the device, and the
// measurements are sampled there (sample()). A host Simulation of the same scene mirrors the state,
// brought up to date (particles and rates copied back, ghosts and sources rebuilt on the host) only
// when something reads it: an output, a checkpoint, or a guard that found a particle to name.
#pragma once

#include <memory>
#include <utility>

#include "device/step_pipeline.hpp"
#include "solver/simulation.hpp"

namespace surge {

template <class PhysicsT>
class DeviceSimulation {
public:
    static constexpr int Dim = PhysicsT::dim;
    using Pipeline = StepPipeline<Dim>;

    // `host` is the scene's simulation as built for the CPU; make_pipeline(host) builds the pipeline.
    template <class MakePipeline>
    DeviceSimulation(Simulation<PhysicsT> host, MakePipeline&& make_pipeline)
        : mirror_(std::move(host)), pipeline_(make_pipeline(mirror_)) {
        pipeline_->load(mirror_.fluid(), nullptr);
    }

    void refresh() { pipeline_->refresh(); }

    Real step() {
        pipeline_->refresh();
        bounds_ = time_step_bounds(mirror_.limits(), pipeline_->extremes());
        const Real dt = bounds_.dt();
        pipeline_->step(dt, steps_);
        time_ += dt;
        ++steps_;
        synced_ = false;
        return dt;
    }

    // Measurements read where the state is: only their values come back.
    void sample(const SamplePlan<Dim>& plan, std::vector<double>& values) { pipeline_->sample(plan, values); }

    long count_flagged(const ParticleGuard<Dim>& g) { return synced_ ? mirror_.count_flagged(g) : pipeline_->count_flagged(g); }

    void remove_particles(const std::vector<char>& keep) {
        sync();
        mirror_.remove_particles(keep);
        pipeline_->load(mirror_.fluid(), nullptr);
        synced_ = false;
    }

    template <class A>
    void archive(A& a) {
        if constexpr (A::reading) {
            mirror_.archive(a);
            time_ = mirror_.time();
            steps_ = mirror_.steps();
            bounds_ = mirror_.last_bounds();
            // A checkpoint's rates were evaluated at the state it holds: the pipeline takes them as they are.
            pipeline_->load(mirror_.fluid(), mirror_.fresh() ? &mirror_.rates() : nullptr);
            synced_ = false;
        } else {
            sync();
            mirror_.archive(a);
        }
    }

    Real time() const { return time_; }
    long steps() const { return steps_; }
    const TimeStepBounds& last_bounds() const { return bounds_; }
    PhaseTimes& phase_times() { return pipeline_->phase_times(); }
    const char* backend() const { return pipeline_->backend(); }

    // What does not change during a run, read from the mirror as it is.
    const PhysicsT& physics() const { return mirror_.physics(); }
    const WallParticles<Dim>& walls() const { return mirror_.walls(); }
    const CellList<Dim>& wall_cells() const { return mirror_.wall_cells(); }
    const WallParticles<Dim>& dummies() const { return mirror_.dummies(); }
    const CellGrid<Dim>& grid() const { return mirror_.grid(); }
    const std::vector<SolidBody<Dim>>& bodies() const { return mirror_.bodies(); }

    // The current state and what is built from it, copied back first.
    const FluidParticles<Dim>& fluid() const { return synced().fluid(); }
    const CellList<Dim>& fluid_cells() const { return synced().fluid_cells(); }
    const std::vector<FluidRates<Dim>>& rates() const { return synced().rates(); }
    const SourceBlock<Dim>& sources() const { return synced().sources(); }
    const CellList<Dim>& source_cells() const { return synced().source_cells(); }
    Index ghost_count() const { return synced().ghost_count(); }
    const SourceBlock<Dim>& dummy_block() const { return synced().dummy_block(); }
    Index dummy_slot(Index w) const { return synced().dummy_slot(w); }

private:
    void sync() const {
        if (synced_) return;
        FluidParticles<Dim> f;
        std::vector<FluidRates<Dim>> rates;
        pipeline_->store(f, rates);
        mirror_.adopt(std::move(f), std::move(rates), time_, steps_, bounds_);
        synced_ = true;
    }

    const Simulation<PhysicsT>& synced() const {
        sync();
        return mirror_;
    }

    // mutable: reading the state copies it back, which changes no result.
    mutable Simulation<PhysicsT> mirror_;
    std::unique_ptr<Pipeline> pipeline_;
    mutable bool synced_ = false;
    Real time_ = 0;
    long steps_ = 0;
    TimeStepBounds bounds_{};
};

}  // namespace surge
