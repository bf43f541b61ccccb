// SPDX-License-Identifier: BSD-3-Clause
// Whether the CUDA tests can run here; they skip, saying why, where not.
#pragma once

#include <cuda_runtime.h>

#include <string>

namespace surge::test {

inline bool have_device(std::string& why) {
    int n = 0;
    const cudaError_t e = cudaGetDeviceCount(&n);
    if (e != cudaSuccess) why = cudaGetErrorString(e);
    else if (n == 0) why = "no CUDA device";
    return e == cudaSuccess && n > 0;
}

}  // namespace surge::test
