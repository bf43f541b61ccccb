// SPDX-License-Identifier: BSD-3-Clause
// SURGE_HD marks functions that a future CUDA backend compiles for host and device.
#pragma once

#if defined(__CUDACC__)
#define SURGE_HD __host__ __device__ inline
#else
#define SURGE_HD inline
#endif
