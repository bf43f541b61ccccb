// SPDX-License-Identifier: BSD-3-Clause
// The pair terms compiled by nvcc for the device give what the host gives: 10^5 random pairs
// (tests/pair_sample.hpp), the whole pair sum of the baseline and the modern physics, in 2D and 3D,
// evaluated by the same SURGE_HD function on both sides; FP64 to 1e-12 relative, FP32 to 1e-5 of
// each rate's scale over the sample. Without a CUDA device the test skips and says so.
#include <cuda_runtime.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cuda/have_device.hpp"
#include "pair_sample.hpp"

namespace surge {
namespace {

template <class T, class PhysicsT, int Dim>
__global__ void pair_rates_kernel(PhysicsT phys, const PairSample<Dim>* samples, FluidRates<Dim, T>* out, int n) {
    const int k = blockIdx.x * blockDim.x + threadIdx.x;
    if (k < n) out[k] = pair_rates<T>(phys, samples[k]);
}

#define CUDA_OK(call)                                                                   \
    do {                                                                                \
        const cudaError_t e = (call);                                                   \
        ASSERT_EQ(e, cudaSuccess) << #call << ": " << cudaGetErrorString(e);           \
    } while (0)

using test::have_device;

template <class T, class PhysicsT, int Dim = PhysicsT::dim>
void run_on_device(const PhysicsT& phys, const std::vector<PairSample<Dim>>& s, std::vector<FluidRates<Dim, T>>& out) {
    const int n = static_cast<int>(s.size());
    PairSample<Dim>* d_s = nullptr;
    FluidRates<Dim, T>* d_out = nullptr;
    CUDA_OK(cudaMalloc(&d_s, n * sizeof(PairSample<Dim>)));
    CUDA_OK(cudaMalloc(&d_out, n * sizeof(FluidRates<Dim, T>)));
    CUDA_OK(cudaMemcpy(d_s, s.data(), n * sizeof(PairSample<Dim>), cudaMemcpyHostToDevice));
    pair_rates_kernel<T, PhysicsT, Dim><<<(n + 255) / 256, 256>>>(phys, d_s, d_out, n);
    CUDA_OK(cudaGetLastError());
    out.resize(n);
    CUDA_OK(cudaMemcpy(out.data(), d_out, n * sizeof(FluidRates<Dim, T>), cudaMemcpyDeviceToHost));
    CUDA_OK(cudaFree(d_s));
    CUDA_OK(cudaFree(d_out));
}

template <class T, int Dim>
double component(const FluidRates<Dim, T>& r, int c) {
    if (c < Dim) return r.dv_dt[c];
    if (c < 2 * Dim) return r.xsph_dv[c - Dim];
    return r.drho_dt;
}

// Worst |device - host| over each rate component's largest host value.
// Prints "pair_agreement,<physics>,<Dim>D,<precision>,<worst relative>" for bench/gpu_check.
template <class T, class PhysicsT, int Dim = PhysicsT::dim>
void expect_device_matches_host(const PhysicsT& phys, const char* name, double tolerance) {
    const auto samples = random_pair_samples<Dim>(100000, 41);
    std::vector<FluidRates<Dim, T>> device;
    run_on_device<T>(phys, samples, device);
    if (::testing::Test::HasFatalFailure()) return;
    std::vector<FluidRates<Dim, double>> exact;
    std::vector<FluidRates<Dim, T>> host;
    for (const auto& s : samples) {
        exact.push_back(pair_rates<double>(phys, s));
        host.push_back(pair_rates<T>(phys, s));
    }
    double worst_relative = 0;
    for (int c = 0; c < 2 * Dim + 1; ++c) {
        double scale = 0, worst = 0;
        for (const auto& e : exact) scale = std::max(scale, std::abs(component(e, c)));
        for (std::size_t k = 0; k < samples.size(); ++k)
            worst = std::max(worst, std::abs(component(device[k], c) - component(host[k], c)));
        EXPECT_LE(worst, tolerance * scale) << "component " << c << " of " << Dim << "D, " << sizeof(T) * 8 << "-bit";
        if (scale > 0) worst_relative = std::max(worst_relative, worst / scale);
    }
    std::printf("pair_agreement,%s,%dD,fp%d,%.3e\n", name, Dim, static_cast<int>(sizeof(T) * 8), worst_relative);
}

TEST(DevicePairs, DeviceAndHostAgree) {
    std::string why;
    if (!have_device(why)) GTEST_SKIP() << "needs a CUDA device (" << why << "): run bench/gpu_check on a GPU machine";
    expect_device_matches_host<double>(baseline_physics<2>(), "baseline", 1e-12);
    expect_device_matches_host<double>(baseline_physics<3>(), "baseline", 1e-12);
    expect_device_matches_host<double>(modern_physics<2>(), "modern", 1e-12);
    expect_device_matches_host<double>(modern_physics<3>(), "modern", 1e-12);
    expect_device_matches_host<float>(baseline_physics<2>(), "baseline", 1e-5);
    expect_device_matches_host<float>(baseline_physics<3>(), "baseline", 1e-5);
    expect_device_matches_host<float>(modern_physics<2>(), "modern", 1e-5);
    expect_device_matches_host<float>(modern_physics<3>(), "modern", 1e-5);
}

}  // namespace
}  // namespace surge
