// SPDX-License-Identifier: BSD-3-Clause
// The CUDA pipeline for baseline physics in 3D, FP64 and FP32 (device/make_cuda_pipeline_impl.cuh).
#include "device/make_cuda_pipeline_impl.cuh"

namespace surge {

template std::unique_ptr<StepPipeline<3>> make_cuda_pipeline(const Simulation<BaselinePhysics<3>>&, Precision);

}  // namespace surge
