// SPDX-License-Identifier: BSD-3-Clause
// Cell-linked list built as count -> scan -> scatter (after Cabana's LinkedCellList): after build(),
// the particles of cell c are order[cell_start[c] .. cell_start[c+1]), and a caller that copies its
// data in `order` gets particles stored cell by cell, so neighbour loops read memory in sequence.
#pragma once

#include <vector>

#include "neighbours/cell_grid.hpp"

namespace surge {

template <int Dim>
class CellList {
public:
    void build(const CellGrid<Dim>& grid, const std::vector<Vec<Dim>>& x) {
        grid_ = grid;
        const Index n = static_cast<Index>(x.size());
        const Index n_cells = grid.cell_count();
        cell_of_.resize(n);
        cell_start_.assign(n_cells + 1, 0);
        order_.resize(n);

        // Count.
        for (Index i = 0; i < n; ++i) {
            cell_of_[i] = grid.cell_of(x[i]);
            ++cell_start_[cell_of_[i] + 1];
        }
        // Scan.
        for (Index c = 0; c < n_cells; ++c) cell_start_[c + 1] += cell_start_[c];
        // Scatter; ascending i within a cell keeps the sort stable.
        fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
        for (Index i = 0; i < n; ++i) order_[fill_[cell_of_[i]]++] = i;
    }

    const CellGrid<Dim>& grid() const { return grid_; }
    const std::vector<Index>& order() const { return order_; }
    const std::vector<Index>& cell_start() const { return cell_start_; }

    // Calls f(k) for every sorted slot k in the cells within reach of x (k indexes data stored in order()).
    template <class F>
    void for_each_candidate(const Vec<Dim>& x, F&& f) const {
        const auto c = grid_.coords(x);
        std::array<Index, Dim> lo, hi;
        for (int a = 0; a < Dim; ++a) {
            lo[a] = c[a] >= grid_.reach ? c[a] - grid_.reach : 0;
            hi[a] = c[a] + grid_.reach < grid_.dims[a] ? c[a] + grid_.reach : grid_.dims[a] - 1;
        }
        if constexpr (Dim == 2) {
            for (Index cy = lo[1]; cy <= hi[1]; ++cy) {
                // Cells adjacent in x are adjacent in memory: one contiguous run per row.
                const Index first = grid_.linear({lo[0], cy});
                const Index last = grid_.linear({hi[0], cy});
                for (Index k = cell_start_[first]; k < cell_start_[last + 1]; ++k) f(k);
            }
        } else {
            for (Index cz = lo[2]; cz <= hi[2]; ++cz)
                for (Index cy = lo[1]; cy <= hi[1]; ++cy) {
                    const Index first = grid_.linear({lo[0], cy, cz});
                    const Index last = grid_.linear({hi[0], cy, cz});
                    for (Index k = cell_start_[first]; k < cell_start_[last + 1]; ++k) f(k);
                }
        }
    }

private:
    CellGrid<Dim> grid_{};
    std::vector<Index> cell_of_;
    std::vector<Index> cell_start_;
    std::vector<Index> order_;
    std::vector<Index> fill_;
};

}  // namespace surge
