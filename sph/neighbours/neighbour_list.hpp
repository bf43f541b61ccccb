// SPDX-License-Identifier: BSD-3-Clause
// Neighbour lists with a skin (Verlet 1967; Allen & Tildesley 2017, sec. 5.3.1; LAMMPS' `neighbor`):
// row i holds every particle j with |x_i - x_j| < radius = support + skin at the positions of the
// build, in the order a cell-list pass visits them. While no particle has moved more than skin / 2
// since, every pair closer than the support is in it, since two particles approach each other by at
// most skin; a pass over the rows then skips the cell search and most of the failing distance tests.
//
// Built as count -> scan -> scatter over a cell list of the same positions (after Cabana's
// VerletList): each row counted, the counts scanned into row starts, each row filled in place. Rows
// are independent, so both passes run in parallel and give the serial result on any thread count.
#pragma once

#include <omp.h>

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
        const Real radius2 = radius * radius;
        row_start_.resize(n + 1);
        row_start_[0] = 0;
        auto for_each_neighbour = [&](Index i, auto&& f) {
            cells.for_each_candidate(x[i], [&](Index j) {
                if ((x[i] - x[j]).squaredNorm() < radius2 && keep(i, j)) f(j);
            });
        };
#pragma omp parallel for schedule(static)
        for (Index i = 0; i < n; ++i) {
            Index count = 0;
            for_each_neighbour(i, [&](Index) { ++count; });
            row_start_[i + 1] = count;
        }
        for (Index i = 0; i < n; ++i) row_start_[i + 1] += row_start_[i];
        neighbours_.resize(row_start_[n]);
#pragma omp parallel for schedule(static)
        for (Index i = 0; i < n; ++i) {
            Index* out = neighbours_.data() + row_start_[i];
            for_each_neighbour(i, [&](Index j) { *out++ = j; });
        }
    }

    Index rows() const { return static_cast<Index>(row_start_.size()) - 1; }
    Index size() const { return static_cast<Index>(neighbours_.size()); }  // entries in all rows
    const Index* row_start() const { return row_start_.data(); }           // rows() + 1 entries
    const Index* neighbours() const { return neighbours_.data(); }
    std::size_t bytes() const { return (row_start_.capacity() + neighbours_.capacity()) * sizeof(Index); }

private:
    std::vector<Index> row_start_;
    std::vector<Index> neighbours_;
};

}  // namespace surge
