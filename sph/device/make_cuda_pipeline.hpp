// SPDX-License-Identifier: BSD-3-Clause
// The CUDA pipeline as the host code sees it: a StepPipeline made from the scene's host simulation,
// compiled by nvcc in make_cuda_pipeline_*.cu for the physics of device/device_physics.hpp. A build
// without CUDA (SURGE_CUDA off) has cuda_unavailable.cpp instead, which says so.
#pragma once

#include <memory>
#include <string>

#include "device/step_pipeline.hpp"
#include "solver/run_options.hpp"
#include "solver/simulation.hpp"

namespace surge {

// True when this build has the CUDA backend and the machine a CUDA device; else false, and why.
bool cuda_available(std::string& why);

// The name, memory and compute capability of the device the pipeline runs on.
std::string cuda_device_name();

template <class PhysicsT>
std::unique_ptr<StepPipeline<PhysicsT::dim>> make_cuda_pipeline(const Simulation<PhysicsT>& host, Precision precision);

}  // namespace surge
