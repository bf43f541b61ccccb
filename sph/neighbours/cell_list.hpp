// SPDX-License-Identifier: BSD-3-Clause
// Cell-linked list built as count -> scan -> scatter (after Cabana's LinkedCellList): after build(),
// the particles of cell c are order[cell_start[c] .. cell_start[c+1]), and a caller that copies its
// data in `order` gets particles stored cell by cell, so neighbour loops read memory in sequence.
//
// The list spans only the box of cells its particles occupy, not the whole grid: a dam break fills a
// few per cent of its tank and splash room, and passes over empty cells cost more than the particles.
// Cells keep their grid coordinates (the box is an integer offset), and the box keeps the grid's
// row-major order, so the sorted order and every candidate sequence are those of the whole grid.
// Count and scatter run in parallel over fixed chunks of particles, each with its own counts, and
// each chunk scatters in ascending i: the order is the serial one (stable within a cell).
#pragma once

#include <omp.h>

#include <algorithm>
#include <numeric>
#include <vector>

#include "neighbours/cell_grid.hpp"
#include "neighbours/cell_ranges.hpp"

namespace surge {

template <int Dim>
class CellList {
public:
    void build(const CellGrid<Dim>& grid, const std::vector<Vec<Dim>>& x) {
        grid_ = grid;
        const Index n = static_cast<Index>(x.size());
        coords_.resize(n);
        Index lo[Dim], hi[Dim];
        for (int a = 0; a < Dim; ++a) {
            lo[a] = grid.dims[a];
            hi[a] = -1;
        }
#pragma omp parallel for schedule(static) reduction(min : lo[:Dim]) reduction(max : hi[:Dim])
        for (Index i = 0; i < n; ++i) {
            coords_[i] = grid.coords(x[i]);
            for (int a = 0; a < Dim; ++a) {
                lo[a] = std::min(lo[a], coords_[i][a]);
                hi[a] = std::max(hi[a], coords_[i][a]);
            }
        }
        for (int a = 0; a < Dim; ++a) {
            box_lo_[a] = n > 0 ? lo[a] : 0;
            box_dims_[a] = n > 0 ? hi[a] - lo[a] + 1 : 0;
        }
        const CellRanges<Dim> box{grid_, box_lo_, box_dims_, nullptr};
        const Index n_cells = box.box_cell_count();
        cell_of_.resize(n);
#pragma omp parallel for schedule(static)
        for (Index i = 0; i < n; ++i) cell_of_[i] = box.box_linear(coords_[i]);
        order_.resize(n);
        cell_start_.assign(n_cells + 1, 0);
        const int chunks = std::min<Index>(omp_get_max_threads(), std::max<Index>(1, n / 4096));
        if (chunks <= 1) {
            for (Index i = 0; i < n; ++i) ++cell_start_[cell_of_[i] + 1];
            std::partial_sum(cell_start_.begin(), cell_start_.end(), cell_start_.begin());
            fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
            for (Index i = 0; i < n; ++i) order_[fill_[cell_of_[i]]++] = i;
            return;
        }
        // Chunk t counts into fill_[t * n_cells + c]; those counts become its first slot in each cell.
        fill_.assign(static_cast<std::size_t>(chunks) * n_cells, 0);
        // A thread takes every T-th chunk, so the result does not depend on how many threads run.
#pragma omp parallel num_threads(chunks)
        {
            const int T = omp_get_num_threads();
            for (int t = omp_get_thread_num(); t < chunks; t += T) {
                Index* count = fill_.data() + static_cast<std::size_t>(t) * n_cells;
                for (Index i = chunk_begin(n, chunks, t); i < chunk_begin(n, chunks, t + 1); ++i) ++count[cell_of_[i]];
            }
#pragma omp barrier
#pragma omp for schedule(static)
            for (Index c = 0; c < n_cells; ++c) {
                Index total = 0;
                for (int s = 0; s < chunks; ++s) total += fill_[static_cast<std::size_t>(s) * n_cells + c];
                cell_start_[c + 1] = total;
            }
#pragma omp single
            std::partial_sum(cell_start_.begin(), cell_start_.end(), cell_start_.begin());
#pragma omp for schedule(static)
            for (Index c = 0; c < n_cells; ++c) {
                Index slot = cell_start_[c];
                for (int s = 0; s < chunks; ++s) {
                    Index& k = fill_[static_cast<std::size_t>(s) * n_cells + c];
                    const Index here = k;
                    k = slot;
                    slot += here;
                }
            }
            for (int t = omp_get_thread_num(); t < chunks; t += T) {
                Index* slot = fill_.data() + static_cast<std::size_t>(t) * n_cells;
                for (Index i = chunk_begin(n, chunks, t); i < chunk_begin(n, chunks, t + 1); ++i) order_[slot[cell_of_[i]]++] = i;
            }
        }
    }

    // After the caller stored its particles in order(): the list of that sorted copy, which a new
    // build() would give (same cells, identity order) without counting again.
    void adopt_sorted() { std::iota(order_.begin(), order_.end(), Index{0}); }

    const CellGrid<Dim>& grid() const { return grid_; }
    const std::vector<Index>& order() const { return order_; }
    const std::vector<Index>& cell_start() const { return cell_start_; }

    // The list as a neighbour loop reads it (valid until the next build()).
    CellRanges<Dim> ranges() const { return {grid_, box_lo_, box_dims_, cell_start_.data()}; }

    // Calls f(k) for every sorted slot k in the cells within reach of x (k indexes data stored in order()).
    template <class F>
    void for_each_candidate(const Vec<Dim>& x, F&& f) const {
        ranges().for_each_candidate(x, f);
    }

private:
    static Index chunk_begin(Index n, int chunks, int t) {
        return static_cast<Index>(static_cast<std::int64_t>(n) * t / chunks);
    }

    CellGrid<Dim> grid_{};
    std::array<Index, Dim> box_lo_{};    // grid coordinates of the box's first cell
    std::array<Index, Dim> box_dims_{};  // cells of the box on each axis
    std::vector<std::array<Index, Dim>> coords_;
    std::vector<Index> cell_of_;
    std::vector<Index> cell_start_;
    std::vector<Index> order_;
    std::vector<Index> fill_;
};

}  // namespace surge
