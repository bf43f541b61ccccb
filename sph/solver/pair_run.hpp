// SPDX-License-Identifier: BSD-3-Clause
// A run of one particle's candidate neighbours, taken in three sweeps instead of one loop (host passes):
//
//   offer(j, r_ij, r2)   kept unless r2 >= support^2: written always, counted only when kept (no branch)
//   flush                kernel_at(r2) for every kept pair: sqrt, W and (dW/dr) / r, without a branch,
//                        a loop the compiler vectorises;  then body(j, r_ij, r2, kernel) for each, in order
//
// The same pairs in the same order with the same values as the one loop (each piece of the kernel is the
// same arithmetic, selected instead of branched to: kernels/, core/arithmetic.hpp). What changes is the
// schedule: in the one loop a pair's terms waited on its square root, kernel and division, one long chain
// per pair, and the next pair's chain could hardly start beside it (bench/README.md, twelfth round).
#pragma once

#include "core/vec.hpp"
#include "solver/kernel_at.hpp"

namespace surge {

template <int Dim, int N = 16>
class PairRun {
public:
    explicit PairRun(Real support2) : support2_(support2) {}

    // body(j, r_ij, r2, k) is called for the kept pairs, in the order offered, when the run is full or
    // flushed; the caller flushes after its last candidate.
    template <class PhysicsT, class Body>
    [[gnu::always_inline]] void offer(const PhysicsT& phys, Index j, const Vec<Dim>& r_ij, Real r2, Body&& body) {
        j_[n_] = j;
        r_ij_[n_] = r_ij;
        r2_[n_] = r2;
        n_ += !(r2 >= support2_);  // the one loop's test: a NaN distance is kept, and its NaN reaches the guards
        if (n_ == N) flush(phys, body);
    }

    template <class PhysicsT, class Body>
    [[gnu::always_inline]] void flush(const PhysicsT& phys, Body&& body) {
        for (int a = 0; a < n_; ++a) k_[a] = kernel_at<BranchFree>(phys, r2_[a]);
        for (int a = 0; a < n_; ++a) body(j_[a], r_ij_[a], r2_[a], k_[a]);
        n_ = 0;
    }

private:
    Real support2_;
    int n_ = 0;
    Index j_[N];
    Vec<Dim> r_ij_[N];
    Real r2_[N];
    KernelAt<Real> k_[N];
};

}  // namespace surge
