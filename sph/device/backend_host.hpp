// SPDX-License-Identifier: BSD-3-Clause
// The device pipeline's primitives on the CPU: the same pipeline code as on a GPU (device/pipeline.hpp),
// with std::vector for device memory, an OpenMP loop for a kernel launch, and a stable sort, a scan and
// a reduction written out plainly. It lets the pipeline be checked where no GPU is (`--device host`,
// and tests/test_device_pipeline.cpp); it is not a fast CPU path.
#pragma once

#include <algorithm>
#include <numeric>
#include <vector>

#include "neighbours/cell_grid.hpp"

namespace surge {

struct HostBackend {
    static constexpr const char* name = "host";

    template <class T>
    using Buffer = std::vector<T>;

    // Working space of the sort, scan and reduction (none needed here).
    struct Workspace {};

    // f(i) for i in [0, n); f writes only what belongs to i.
    template <class F>
    static void for_each(Index n, F f) {
#pragma omp parallel for schedule(static)
        for (Index i = 0; i < n; ++i) f(i);
    }

    // Sorts (keys, values) by key, stable; keys < 2^key_bits.
    static void sort_pairs(Buffer<Index>& keys, Buffer<Index>& values, Index n, int /*key_bits*/, Workspace&) {
        std::vector<Index> by_key(n);
        std::iota(by_key.begin(), by_key.end(), Index{0});
        std::stable_sort(by_key.begin(), by_key.end(), [&](Index a, Index b) { return keys[a] < keys[b]; });
        std::vector<Index> k(n), v(n);
        for (Index s = 0; s < n; ++s) {
            k[s] = keys[by_key[s]];
            v[s] = values[by_key[s]];
        }
        std::copy(k.begin(), k.end(), keys.begin());
        std::copy(v.begin(), v.end(), values.begin());
    }

    // out[i] = in[0] + ... + in[i-1]; returns the sum of all n.
    static Index exclusive_scan(const Buffer<Index>& in, Buffer<Index>& out, Index n, Workspace&) {
        Index sum = 0;
        for (Index i = 0; i < n; ++i) {
            const Index here = in[i];
            out[i] = sum;
            sum += here;
        }
        return sum;
    }

    // op over f(0) ... f(n-1), starting from init.
    template <class R, class F, class Op>
    static R reduce(Index n, R init, F f, Op op, Workspace&) {
        R r = init;
        for (Index i = 0; i < n; ++i) r = op(r, f(i));
        return r;
    }

    template <class T>
    static T* data(Buffer<T>& b) { return b.data(); }
    template <class T>
    static const T* data(const Buffer<T>& b) { return b.data(); }

    template <class T>
    static void upload(Buffer<T>& to, const std::vector<T>& from) { to = from; }
    template <class T>
    static void download(std::vector<T>& to, const Buffer<T>& from, Index n) { to.assign(from.begin(), from.begin() + n); }

    static void fence() {}
};

}  // namespace surge
