// SPDX-License-Identifier: BSD-3-Clause
// Runs a scene's simulation in the device pipeline: the host simulation as built for the scene becomes
// the mirror of a DeviceSimulation, whose pipeline is the CUDA one or, for --device host, the same
// pipeline on the CPU. run_scene has already refused what the pipeline does not run (device_refusal).
// Compiled in its own file (run_on_device.cpp) for the physics of device/device_physics.hpp, so the
// pipeline's code does not share a translation unit, and the compiler's inlining budget, with the
// CPU engine's pair loop (together they made the CPU's pair passes 2.5 % slower).
#pragma once

#include "device/device_physics.hpp"
#include "io/checkpoint.hpp"
#include "solver/run_context.hpp"
#include "solver/simulation.hpp"

namespace surge {

template <class PhysicsT>
RunSummary run_on_device(Simulation<PhysicsT>&& sim, const Scene& scene, const RunOptions& opts,
                         const RunContext<PhysicsT::dim>& ctx, Checkpoint* resume);

extern template RunSummary run_on_device(Simulation<BaselinePhysics<2>>&&, const Scene&, const RunOptions&,
                                         const RunContext<2>&, Checkpoint*);
extern template RunSummary run_on_device(Simulation<ModernPhysics<2>>&&, const Scene&, const RunOptions&,
                                         const RunContext<2>&, Checkpoint*);
extern template RunSummary run_on_device(Simulation<BaselinePhysics<3>>&&, const Scene&, const RunOptions&,
                                         const RunContext<3>&, Checkpoint*);
extern template RunSummary run_on_device(Simulation<ModernPhysics<3>>&&, const Scene&, const RunOptions&,
                                         const RunContext<3>&, Checkpoint*);

}  // namespace surge
