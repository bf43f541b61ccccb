// SPDX-License-Identifier: BSD-3-Clause
// What this machine's CUDA runtime offers; the pipelines themselves are make_cuda_pipeline_*.cu.
#include <cuda_runtime.h>

#include <sstream>

#include "device/make_cuda_pipeline.hpp"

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

}  // namespace surge
