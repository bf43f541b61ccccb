// SPDX-License-Identifier: BSD-3-Clause
// make_cuda_pipeline's definition, instantiated one physics and dimension per .cu file
// (make_cuda_pipeline_*.cu), so a many-core machine compiles them side by side.
#pragma once

#include "device/backend_cuda.cuh"
#include "device/device_physics.hpp"
#include "device/make_cuda_pipeline.hpp"
#include "device/pipeline.hpp"

namespace surge {

template <class PhysicsT>
std::unique_ptr<StepPipeline<PhysicsT::dim>> make_cuda_pipeline(const Simulation<PhysicsT>& host, Precision precision) {
    if (precision == Precision::fp32) return std::make_unique<Pipeline<PhysicsT, CudaBackend, float>>(host);
    return std::make_unique<Pipeline<PhysicsT, CudaBackend, double>>(host);
}

}  // namespace surge
