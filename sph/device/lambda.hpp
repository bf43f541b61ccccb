// SPDX-License-Identifier: BSD-3-Clause
// A loop body a backend launches: a device lambda under nvcc (needs --extended-lambda), a plain
// by-value lambda on the host. By value, so a body captures views (pointers, sizes), never `this`.
#pragma once

#if defined(__CUDACC__)
#define SURGE_LAMBDA [=] __host__ __device__
#else
#define SURGE_LAMBDA [=]
#endif
