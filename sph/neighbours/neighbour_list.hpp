// SPDX-License-Identifier: BSD-3-Clause
// Neighbour lists with a skin (Verlet 1967; Allen & Tildesley 2017, sec. 5.3.1; LAMMPS' `neighbor`):
// row i holds every particle j with |x_i - x_j| < radius = support + skin at the positions of the
// build, in the order a cell-list pass visits them. While no particle has moved more than skin / 2
// since, every pair closer than the support is in it, since two particles approach each other by at
// most skin; a pass over the rows then skips the cell search and most of the failing distance tests.
//
// Built as count -> scan -> scatter over a cell list of the same positions (after Cabana's
// VerletList), with one search: each thread finds a contiguous range of rows into a buffer of its own
// and counts them, the counts are scanned into row starts, and each buffer is copied into place. The
// rows do not depend on the thread count.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "neighbours/cell_ranges.hpp"

namespace surge {

template <int Dim>
class NeighbourList {
public:
    // x: n positions stored in the order `cells` indexes (its grid's search radius >= radius);
    // keep(i, j): which of the pairs within radius row i holds (all of them, or j > i alone).
    template <class Keep>
    void build(const Vec<Dim>* x, Index n, const CellRanges<Dim>& cells, Real radius, Keep keep) {
        build(x, n, x, cells, radius, keep);
    }

    // Rows of the n points x against other points y, stored in the order `cells` indexes: row i holds
    // every j with |x_i - y_j| < radius, ascending (the cell pass visits them so).
    template <class Keep>
    void build(const Vec<Dim>* x, Index n, const Vec<Dim>* y, const CellRanges<Dim>& cells, Real radius, Keep keep) {
        const Real radius2 = radius * radius;
        row_start_.resize(n + 1);
        row_start_[0] = 0;
        reach_.resize(n);
        scratch_.resize(omp_get_max_threads());
#pragma omp parallel
        {
            // Each thread searches a contiguous range of rows once, into its own buffer, and copies it
            // into place once the rows' starts are known.
            const int T = omp_get_num_threads(), t = omp_get_thread_num();
            const Index begin = chunk_begin(n, T, t), end = chunk_begin(n, T, t + 1);
            std::vector<Index>& mine = scratch_[t];
            mine.clear();
            for (Index i = begin; i < end; ++i) {
                const std::size_t before = mine.size();
                Index past = 0;  // one past the row's largest entry
                cells.for_each_candidate(x[i], [&](Index j) {
                    if ((x[i] - y[j]).squaredNorm() < radius2 && keep(i, j)) {
                        mine.push_back(j);
                        past = std::max(past, j + 1);
                    }
                });
                row_start_[i + 1] = static_cast<Index>(mine.size() - before);
                reach_[i] = past;
            }
#pragma omp barrier
#pragma omp single
            {
                for (Index i = 0; i < n; ++i) row_start_[i + 1] += row_start_[i];
                for (Index i = 1; i < n; ++i) reach_[i] = std::max(reach_[i], reach_[i - 1]);
                neighbours_.resize(row_start_[n]);
            }
            std::copy(mine.begin(), mine.end(), neighbours_.begin() + row_start_[begin]);
        }
    }

    Index rows() const { return static_cast<Index>(row_start_.size()) - 1; }
    Index size() const { return static_cast<Index>(neighbours_.size()); }  // entries in all rows
    const Index* row_start() const { return row_start_.data(); }           // rows() + 1 entries
    const Index* neighbours() const { return neighbours_.data(); }
    // reach()[i]: one past the largest entry of rows 0 .. i (0 while they are all empty), so the entries
    // of rows [0, e) all lie below reach()[e - 1]: the part of the points a range of rows can write to
    // (solver/pairwise_rates.hpp).
    const Index* reach() const { return reach_.data(); }
    std::size_t bytes() const {
        std::size_t entries = row_start_.capacity() + neighbours_.capacity() + reach_.capacity();
        for (const auto& s : scratch_) entries += s.capacity();
        return entries * sizeof(Index);
    }

private:
    static Index chunk_begin(Index n, int chunks, int t) {
        return static_cast<Index>(static_cast<std::int64_t>(n) * t / chunks);
    }

    std::vector<Index> row_start_;
    std::vector<Index> neighbours_;
    std::vector<Index> reach_;  // one per row
    std::vector<std::vector<Index>> scratch_;  // per thread: its rows, before they are copied into place
};

}  // namespace surge
