// SPDX-License-Identifier: BSD-3-Clause
// A built cell list as a neighbour loop reads it: the occupied box of cells and where each cell's
// particles start in the sorted data. Plain pointers and values, so the host's CellList and the
// device pipeline's cell arrays give the same view and the same candidate sequence to one loop.
#pragma once

#include <array>

#include "core/device.hpp"
#include "neighbours/cell_grid.hpp"

namespace surge {

template <int Dim>
struct CellRanges {
    CellGrid<Dim> grid;
    std::array<Index, Dim> box_lo;    // grid coordinates of the box's first cell
    std::array<Index, Dim> box_dims;  // cells of the box on each axis
    const Index* cell_start;          // box_cell_count() + 1 entries

    SURGE_HD Index box_cell_count() const {
        Index n = 1;
        for (int a = 0; a < Dim; ++a) n *= box_dims[a];
        return n;
    }

    // Row-major in the box, as CellGrid::linear is in the grid.
    SURGE_HD Index local_linear(const std::array<Index, Dim>& c) const {
        Index k = c[Dim - 1];
        for (int a = Dim - 2; a >= 0; --a) k = k * box_dims[a] + c[a];
        return k;
    }

    SURGE_HD Index box_linear(const std::array<Index, Dim>& c) const {
        std::array<Index, Dim> local;
        for (int a = 0; a < Dim; ++a) local[a] = c[a] - box_lo[a];
        return local_linear(local);
    }

    // Calls f(k) for every sorted slot k in the cells within reach of x (k indexes data stored in cell order).
    template <class F>
    SURGE_HD void for_each_candidate(const Vec<Dim>& x, F&& f) const {
        const auto c = grid.coords(x);
        std::array<Index, Dim> lo, hi;
        for (int a = 0; a < Dim; ++a) {
            // The grid's range clipped to the occupied box, in box coordinates (the cells outside are empty).
            const Index l = c[a] - grid.reach, h = c[a] + grid.reach, top = box_lo[a] + box_dims[a] - 1;
            lo[a] = (l > box_lo[a] ? l : box_lo[a]) - box_lo[a];
            hi[a] = (h < top ? h : top) - box_lo[a];
            if (lo[a] > hi[a]) return;
        }
        if constexpr (Dim == 2) {
            for (Index cy = lo[1]; cy <= hi[1]; ++cy) {
                // Cells adjacent in x are adjacent in memory: one contiguous run per row.
                const Index first = local_linear({lo[0], cy});
                const Index last = local_linear({hi[0], cy});
                for (Index k = cell_start[first]; k < cell_start[last + 1]; ++k) f(k);
            }
        } else {
            for (Index cz = lo[2]; cz <= hi[2]; ++cz)
                for (Index cy = lo[1]; cy <= hi[1]; ++cy) {
                    const Index first = local_linear({lo[0], cy, cz});
                    const Index last = local_linear({hi[0], cy, cz});
                    for (Index k = cell_start[first]; k < cell_start[last + 1]; ++k) f(k);
                }
        }
    }
};

}  // namespace surge
