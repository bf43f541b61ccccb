// SPDX-License-Identifier: BSD-3-Clause
// The CUDA pipeline: device/pipeline.hpp with the CUDA backend, compiled by nvcc for the physics of
// device/device_physics.hpp, in FP64 and FP32 pair arithmetic.
#include <cuda_runtime.h>

#include <sstream>

#include "device/backend_cuda.cuh"
#include "device/device_physics.hpp"
#include "device/make_cuda_pipeline.hpp"
#include "device/pipeline.hpp"

namespace surge {

bool cuda_available(std::string& why) {
    int n = 0;
    const cudaError_t e = cudaGetDeviceCount(&n);
    if (e != cudaSuccess) why = std::string("no usable CUDA device (") + cudaGetErrorString(e) + ")";
    else if (n == 0) why = "no CUDA device on this machine";
    return e == cudaSuccess && n > 0;
}

std::string cuda_device_name() {
    int d = 0;
    cudaDeviceProp p{};
    if (cudaGetDevice(&d) != cudaSuccess || cudaGetDeviceProperties(&p, d) != cudaSuccess) return "none";
    std::ostringstream s;
    s << p.name << " (" << p.totalGlobalMem / (1 << 20) << " MiB, sm_" << p.major << p.minor << ")";
    return s.str();
}

template <class PhysicsT>
std::unique_ptr<StepPipeline<PhysicsT::dim>> make_cuda_pipeline(const Simulation<PhysicsT>& host, Precision precision) {
    if (precision == Precision::fp32) return std::make_unique<Pipeline<PhysicsT, CudaBackend, float>>(host);
    return std::make_unique<Pipeline<PhysicsT, CudaBackend, double>>(host);
}

template std::unique_ptr<StepPipeline<2>> make_cuda_pipeline(const Simulation<BaselinePhysics<2>>&, Precision);
template std::unique_ptr<StepPipeline<2>> make_cuda_pipeline(const Simulation<ModernPhysics<2>>&, Precision);
template std::unique_ptr<StepPipeline<3>> make_cuda_pipeline(const Simulation<BaselinePhysics<3>>&, Precision);
template std::unique_ptr<StepPipeline<3>> make_cuda_pipeline(const Simulation<ModernPhysics<3>>&, Precision);

}  // namespace surge
