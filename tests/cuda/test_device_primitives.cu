// SPDX-License-Identifier: BSD-3-Clause
// The only code the CUDA pipeline does not share with the host's: its backend (device/backend_cuda.cuh).
// Each primitive, and the cell list and ghosts built with them, gives on the GPU what the host's gives:
// the stable sort the same order, the scan and reductions the same sums and maxima, the cell list the
// host CellList's order and cell starts, the ghosts the host GhostMaker's. Skips without a CUDA device.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "cuda/have_device.hpp"
#include "device/backend_cuda.cuh"
#include "device/backend_host.hpp"
#include "device/device_cell_list.hpp"
#include "device/device_ghosts.hpp"
#include "neighbours/cell_list.hpp"

namespace surge {
namespace {

using test::have_device;

#define NEEDS_DEVICE()                                                                               \
    do {                                                                                             \
        std::string why;                                                                             \
        if (!have_device(why)) GTEST_SKIP() << "needs a CUDA device (" << why << "): run bench/gpu_check"; \
    } while (0)

template <class T>
std::vector<T> to_host(const CudaBackend::Buffer<T>& b) {
    std::vector<T> h;
    CudaBackend::download(h, b, static_cast<Index>(b.size()));
    return h;
}

struct Reductions {
    double max;
    long above_half;
};

// A free function: CUDA's extended lambdas may not be defined in a test body (a private member).
Reductions reduce_on_device(const std::vector<double>& x) {
    CudaBackend::Workspace ws;
    CudaBackend::Buffer<double> dx;
    CudaBackend::upload(dx, x);
    const double* px = dx.data();
    const Index n = static_cast<Index>(x.size());
    Reductions r;
    r.max = CudaBackend::reduce(
        n, -1e300, [=] __device__(Index i) { return px[i]; }, [] __host__ __device__(double a, double b) { return a < b ? b : a; }, ws);
    r.above_half = CudaBackend::reduce(
        n, 0L, [=] __device__(Index i) { return long(px[i] > 0.5); }, [] __host__ __device__(long a, long b) { return a + b; }, ws);
    return r;
}

TEST(DevicePrimitives, StableSortScanAndReduceAreTheHosts) {
    NEEDS_DEVICE();
    std::mt19937 rng(5);
    const Index n = 300000;
    std::vector<Index> keys(n), values(n);
    for (Index i = 0; i < n; ++i) {
        keys[i] = static_cast<Index>(rng() % 5000);  // many equal keys: stability shows
        values[i] = i;
    }
    HostBackend::Workspace hw;
    std::vector<Index> hk = keys, hv = values;
    HostBackend::sort_pairs(hk, hv, n, 13, hw);
    CudaBackend::Workspace dw;
    CudaBackend::Buffer<Index> dk, dv;
    CudaBackend::upload(dk, keys);
    CudaBackend::upload(dv, values);
    CudaBackend::sort_pairs(dk, dv, n, 13, dw);
    EXPECT_EQ(to_host(dk), hk);
    EXPECT_EQ(to_host(dv), hv);

    std::vector<Index> counts(n), first(n);
    for (Index i = 0; i < n; ++i) counts[i] = static_cast<Index>(rng() % 4);
    const Index host_total = HostBackend::exclusive_scan(counts, first, n, hw);
    CudaBackend::Buffer<Index> dc, df;
    CudaBackend::upload(dc, counts);
    df.resize(n);
    EXPECT_EQ(CudaBackend::exclusive_scan(dc, df, n, dw), host_total);
    EXPECT_EQ(to_host(df), first);

    std::vector<double> x(n);
    for (double& v : x) v = std::uniform_real_distribution<double>(-1, 1)(rng);
    const Reductions r = reduce_on_device(x);
    EXPECT_EQ(r.max, *std::max_element(x.begin(), x.end()));
    EXPECT_EQ(r.above_half, std::count_if(x.begin(), x.end(), [](double v) { return v > 0.5; }));
}

template <int Dim>
void expect_cells_on_device_as_on_host(const CellGrid<Dim>& grid, const Vec<Dim>& lo, const Vec<Dim>& hi, int n) {
    std::mt19937 rng(9);
    std::vector<Vec<Dim>> x(n);
    for (auto& p : x)
        for (int a = 0; a < Dim; ++a) p[a] = std::uniform_real_distribution<double>(lo[a], hi[a])(rng);
    CellList<Dim> host;
    host.build(grid, x);
    CudaBackend::Buffer<Vec<Dim>> dx;
    CudaBackend::upload(dx, x);
    DeviceCellList<CudaBackend, Dim> device;
    device.build(grid, dx.data(), n);
    CudaBackend::fence();
    EXPECT_EQ(to_host(device.order), host.order());
    EXPECT_EQ(to_host(device.cell_start), host.cell_start());
}

TEST(DevicePrimitives, CellListIsTheHostCellList) {
    NEEDS_DEVICE();
    expect_cells_on_device_as_on_host<2>(CellGrid<2>::covering(Vec<2>(0, 0), Vec<2>(1, 0.6), 0.004), Vec<2>(0.1, 0.0),
                                         Vec<2>(0.5, 0.3), 200000);
    expect_cells_on_device_as_on_host<3>(CellGrid<3>::covering(Vec<3>(0, 0, 0), Vec<3>(0.5, 0.4, 0.6), 0.01),
                                         Vec<3>(0, 0.1, 0), Vec<3>(0.3, 0.4, 0.2), 200000);
}

TEST(DevicePrimitives, GhostsAreTheHostGhosts) {
    NEEDS_DEVICE();
    std::vector<SolidBody<3>> bodies(2);
    bodies[0] = {"tank", {Vec<3>(0, 0, 0), Vec<3>(0.6, 0.3, 0.4)}, true, std::vector<bool>(6, true)};
    bodies[1] = {"column", {Vec<3>(0.3, 0.1, 0), Vec<3>(0.35, 0.15, 0.4)}, false, std::vector<bool>(6, true)};
    GhostMaker<3> maker{mirror_planes(bodies), 0.02, GhostVelocity::mirrored};
    FluidParticles<3> f;
    std::mt19937 rng(4);
    while (f.size() < 100000) {
        Vec<3> x;
        for (int a = 0; a < 3; ++a) x[a] = std::uniform_real_distribution<double>(0.001, bodies[0].box.hi[a] - 0.001)(rng);
        if (!bodies[1].box.contains(x)) f.push_back(x, 1000, 1e-3);
    }
    for (Index i = 0; i < f.size(); ++i) f.v[i] = Vec<3>(0.3, -0.1 * i / f.size(), 0.2);
    Ghosts<3> host;
    maker.make(f, host);
    CudaBackend::Buffer<Vec<3>> dx, dv;
    CudaBackend::upload(dx, f.x);
    CudaBackend::upload(dv, f.v);
    DeviceGhosts<CudaBackend, 3> device(maker);
    device.make(dx.data(), dv.data(), f.size());
    CudaBackend::fence();
    ASSERT_EQ(device.size, host.size());
    EXPECT_EQ(to_host(device.x), host.x);
    EXPECT_EQ(to_host(device.v), host.v);
    EXPECT_EQ(to_host(device.source), host.source);
    EXPECT_EQ(to_host(device.body), host.body);
}

}  // namespace
}  // namespace surge
