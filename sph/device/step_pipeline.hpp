// SPDX-License-Identifier: BSD-3-Clause
// What DeviceSimulation asks of a device pipeline, whatever its backend and arithmetic: the state in
// and out at the intervals that need it, the Verlet step, the time-step extremes and the guard count.
// An interface, so the host code (run loop, measurements, output) is compiled once by the C++ compiler
// and only the pipeline itself by nvcc (device/pipeline.hpp, device/make_cuda_pipeline_*.cu).
#pragma once

#include <memory>
#include <vector>

#include "integrate/time_step.hpp"
#include "interactions/pair.hpp"
#include "measure/sample_plan.hpp"
#include "particles/fluid_particles.hpp"
#include "solver/escape_check.hpp"
#include "solver/phase_times.hpp"

namespace surge {

template <int Dim>
class StepPipeline {
public:
    virtual ~StepPipeline() = default;
    // A new state (in cell order); with its rates when they are known, else they are evaluated first.
    virtual void load(const FluidParticles<Dim>& f, const std::vector<FluidRates<Dim>>* rates) = 0;
    // The current state and its rates (refreshed first).
    virtual void store(FluidParticles<Dim>& f, std::vector<FluidRates<Dim>>& rates) = 0;
    // Rates of the current state, when the last step or load did not leave them.
    virtual void refresh() = 0;
    virtual StateExtremes extremes() = 0;
    // One step of the scene's scheme (solver/simulation.hpp); step_index counts the steps before it,
    // which says when the density filter is due.
    virtual void step(Real dt, long step_index) = 0;
    virtual long count_flagged(const ParticleGuard<Dim>& g) = 0;
    // The plan's values at the current state, laid out as sample_values() lays them out.
    virtual void sample(const SamplePlan<Dim>& plan, std::vector<double>& values) = 0;
    virtual PhaseTimes& phase_times() = 0;
    virtual const char* backend() const = 0;
};

}  // namespace surge
