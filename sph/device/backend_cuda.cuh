// SPDX-License-Identifier: BSD-3-Clause
// The device pipeline's primitives on an NVIDIA GPU: device memory that owns itself, one kernel launch
// per loop (a thread per index), CUB's stable radix sort of (key, index) pairs limited to the key bits
// in use, CUB's exclusive scan and reduction. Compiled by nvcc only (device/make_cuda_pipeline_*.cu).
// An error of the CUDA runtime throws, naming the call; kernel errors surface at the next fence.
#pragma once

#include <cuda_runtime.h>

#include <cub/device/device_radix_sort.cuh>
#include <cub/device/device_reduce.cuh>
#include <cub/device/device_scan.cuh>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "neighbours/cell_grid.hpp"

namespace surge {

inline void cuda_check(cudaError_t e, const char* what) {
    if (e != cudaSuccess) throw std::runtime_error(std::string("CUDA: ") + what + ": " + cudaGetErrorString(e));
}

template <class F>
__global__ void for_each_kernel(Index n, F f) {
    const Index i = static_cast<Index>(blockIdx.x) * static_cast<Index>(blockDim.x) + static_cast<Index>(threadIdx.x);
    if (i < n) f(i);
}

struct CudaBackend {
    static constexpr const char* name = "cuda";
    static constexpr int block = 256;

    // Device memory of n T's. resize() keeps nothing when it grows: every pipeline phase writes a buffer
    // before it reads it.
    template <class T>
    class Buffer {
    public:
        Buffer() = default;
        Buffer(const Buffer&) = delete;
        Buffer& operator=(const Buffer&) = delete;
        Buffer(Buffer&& o) noexcept : p_(std::exchange(o.p_, nullptr)), n_(std::exchange(o.n_, 0)), cap_(std::exchange(o.cap_, 0)) {}
        Buffer& operator=(Buffer&& o) noexcept {
            std::swap(p_, o.p_);
            std::swap(n_, o.n_);
            std::swap(cap_, o.cap_);
            return *this;
        }
        ~Buffer() { cudaFree(p_); }

        void resize(std::size_t n) {
            if (n > cap_) {
                cudaFree(p_);
                p_ = nullptr;
                cuda_check(cudaMalloc(&p_, n * sizeof(T)), "cudaMalloc");
                cap_ = n;
            }
            n_ = n;
        }
        std::size_t size() const { return n_; }
        T* data() { return p_; }
        const T* data() const { return p_; }

    private:
        T* p_ = nullptr;
        std::size_t n_ = 0, cap_ = 0;
    };

    // CUB's temporary storage, the sort's second key and value buffers, and the reduction's items.
    struct Workspace {
        Buffer<unsigned char> temp, items, result;
        Buffer<Index> keys, values;
    };

    template <class F>
    static void for_each(Index n, F f) {
        if (n <= 0) return;
        for_each_kernel<<<(n + block - 1) / block, block>>>(n, f);
        cuda_check(cudaGetLastError(), "kernel launch");
    }

    static void sort_pairs(Buffer<Index>& keys, Buffer<Index>& values, Index n, int key_bits, Workspace& ws) {
        if (n <= 1) return;
        ws.keys.resize(n);
        ws.values.resize(n);
        cub::DoubleBuffer<Index> k(keys.data(), ws.keys.data()), v(values.data(), ws.values.data());
        std::size_t bytes = 0;
        cuda_check(cub::DeviceRadixSort::SortPairs(nullptr, bytes, k, v, n, 0, key_bits), "radix sort (size)");
        ws.temp.resize(bytes);
        cuda_check(cub::DeviceRadixSort::SortPairs(ws.temp.data(), bytes, k, v, n, 0, key_bits), "radix sort");
        // The sorted data may have ended in the second buffers: make them the first.
        if (k.Current() != keys.data()) std::swap(keys, ws.keys);
        if (v.Current() != values.data()) std::swap(values, ws.values);
    }

    static Index exclusive_scan(const Buffer<Index>& in, Buffer<Index>& out, Index n, Workspace& ws) {
        if (n <= 0) return 0;
        std::size_t bytes = 0;
        cuda_check(cub::DeviceScan::ExclusiveSum(nullptr, bytes, in.data(), out.data(), n), "scan (size)");
        ws.temp.resize(bytes);
        cuda_check(cub::DeviceScan::ExclusiveSum(ws.temp.data(), bytes, in.data(), out.data(), n), "scan");
        Index last_in = 0, last_out = 0;
        cuda_check(cudaMemcpy(&last_in, in.data() + n - 1, sizeof(Index), cudaMemcpyDeviceToHost), "scan total");
        cuda_check(cudaMemcpy(&last_out, out.data() + n - 1, sizeof(Index), cudaMemcpyDeviceToHost), "scan total");
        return last_out + last_in;
    }

    template <class R, class F, class Op>
    static R reduce(Index n, R init, F f, Op op, Workspace& ws) {
        if (n <= 0) return init;
        ws.items.resize(n * sizeof(R));
        ws.result.resize(sizeof(R));
        R* items = reinterpret_cast<R*>(ws.items.data());
        R* result = reinterpret_cast<R*>(ws.result.data());
        for_each(n, [=] __device__(Index i) { items[i] = f(i); });
        std::size_t bytes = 0;
        cuda_check(cub::DeviceReduce::Reduce(nullptr, bytes, items, result, n, op, init), "reduce (size)");
        ws.temp.resize(bytes);
        cuda_check(cub::DeviceReduce::Reduce(ws.temp.data(), bytes, items, result, n, op, init), "reduce");
        R r;
        cuda_check(cudaMemcpy(&r, result, sizeof(R), cudaMemcpyDeviceToHost), "reduce result");
        return r;
    }

    template <class T>
    static T* data(Buffer<T>& b) { return b.data(); }
    template <class T>
    static const T* data(const Buffer<T>& b) { return b.data(); }

    template <class T>
    static void upload(Buffer<T>& to, const std::vector<T>& from) {
        to.resize(from.size());
        if (!from.empty())
            cuda_check(cudaMemcpy(to.data(), from.data(), from.size() * sizeof(T), cudaMemcpyHostToDevice), "upload");
    }
    template <class T>
    static void download(std::vector<T>& to, const Buffer<T>& from, Index n) {
        to.resize(n);
        if (n > 0) cuda_check(cudaMemcpy(to.data(), from.data(), n * sizeof(T), cudaMemcpyDeviceToHost), "download");
    }

    static void fence() { cuda_check(cudaDeviceSynchronize(), "kernel"); }
};

}  // namespace surge
