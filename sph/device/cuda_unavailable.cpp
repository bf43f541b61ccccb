// SPDX-License-Identifier: BSD-3-Clause
// A build without the CUDA backend (cmake -DSURGE_CUDA=OFF): --device cuda is refused with the reason.
#include "device/make_cuda_pipeline.hpp"

namespace surge {

bool cuda_available(std::string& why) {
    why = "this surge was built without the CUDA backend; rebuild with cmake -DSURGE_CUDA=ON (needs nvcc)";
    return false;
}

std::string cuda_device_name() { return "none"; }

}  // namespace surge
