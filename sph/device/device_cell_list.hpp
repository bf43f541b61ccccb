// SPDX-License-Identifier: BSD-3-Clause
// A cell list in device memory, built as neighbours/cell_list.hpp builds it on the host, with the
// primitives a GPU has: cell keys over the box of occupied cells (row-major in the box), a stable sort
// of (key, index), and each cell's first slot by binary search in the sorted keys. A stable sort by
// cell is what count -> scan -> scatter gives, so order and candidate sequences are the host's.
#pragma once

#include <array>

#include "device/lambda.hpp"
#include "neighbours/cell_ranges.hpp"

namespace surge {

template <class Backend, int Dim>
struct DeviceCellList {
    template <class U>
    using Buf = typename Backend::template Buffer<U>;

    Buf<Index> key, order, cell_start;
    CellRanges<Dim> ranges{};  // points into cell_start
    typename Backend::Workspace ws;

    // Data copied in `order` is stored cell by cell; `ranges` then finds its candidates.
    void build(const CellGrid<Dim>& grid, const Vec<Dim>* x, Index n) {
        using Bounds = std::array<Index, 2 * Dim>;  // lowest cell on each axis, then highest
        Bounds none;
        for (int a = 0; a < Dim; ++a) {
            none[a] = grid.dims[a];
            none[Dim + a] = -1;
        }
        const Bounds box = Backend::reduce(
            n, none,
            SURGE_LAMBDA(Index i) {
                const auto k = grid.coords(x[i]);
                Bounds b;
                for (int a = 0; a < Dim; ++a) b[a] = b[Dim + a] = k[a];
                return b;
            },
            SURGE_LAMBDA(const Bounds& l, const Bounds& r) {
                Bounds b;
                for (int a = 0; a < Dim; ++a) {
                    b[a] = l[a] < r[a] ? l[a] : r[a];
                    b[Dim + a] = l[Dim + a] > r[Dim + a] ? l[Dim + a] : r[Dim + a];
                }
                return b;
            },
            ws);
        CellRanges<Dim> r{grid, {}, {}, nullptr};
        for (int a = 0; a < Dim; ++a) {
            r.box_lo[a] = n > 0 ? box[a] : 0;
            r.box_dims[a] = n > 0 ? box[Dim + a] - box[a] + 1 : 0;
        }
        const Index n_cells = r.box_cell_count();
        key.resize(n);
        order.resize(n);
        Index* k = Backend::data(key);
        Index* o = Backend::data(order);
        Backend::for_each(n, SURGE_LAMBDA(Index i) {
            k[i] = r.box_linear(grid.coords(x[i]));
            o[i] = i;
        });
        int bits = 1;
        while (bits < 31 && (Index{1} << bits) < n_cells) ++bits;
        Backend::sort_pairs(key, order, n, bits, ws);
        cell_start.resize(n_cells + 1);
        Index* start = Backend::data(cell_start);
        const Index* sorted = Backend::data(key);
        Backend::for_each(n_cells + 1, SURGE_LAMBDA(Index cell) {
            Index lo = 0, hi = n;  // the first slot whose key is not below `cell`
            while (lo < hi) {
                const Index mid = lo + (hi - lo) / 2;
                if (sorted[mid] < cell) lo = mid + 1;
                else hi = mid;
            }
            start[cell] = lo;
        });
        r.cell_start = start;
        ranges = r;
    }
};

}  // namespace surge
