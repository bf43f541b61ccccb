// SPDX-License-Identifier: BSD-3-Clause
// Uniform grid of cells of side search_radius / subdivisions, so every neighbour of a particle lies
// within `reach` = subdivisions cells of its own on each axis. Two subdivisions (cells of h for a 2h
// support) scan 5^Dim cells of h^Dim instead of 3^Dim of (2h)^Dim: 31% fewer candidates in 2D, 42% in 3D.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "core/device.hpp"
#include "core/vec.hpp"

namespace surge {

using Index = std::int32_t;

template <int Dim>
struct CellGrid {
    Vec<Dim> origin;
    Real cell_size;
    Real inv_cell_size;
    Index reach;  // cells to scan on each side
    std::array<Index, Dim> dims;

    // Covers [lo, hi]. Cells are a little larger than radius / subdivisions: with exactly that size,
    // rounding in (x - origin) / size could put two particles one radius apart reach + 1 cells apart.
    static CellGrid covering(const Vec<Dim>& lo, const Vec<Dim>& hi, Real search_radius, int subdivisions = 2) {
        CellGrid g;
        g.origin = lo;
        g.reach = subdivisions;
        g.cell_size = search_radius / subdivisions * (1.0 + 1e-9);
        g.inv_cell_size = 1.0 / g.cell_size;
        for (int a = 0; a < Dim; ++a)
            g.dims[a] = std::max<Index>(1, static_cast<Index>(std::ceil((hi[a] - lo[a]) * g.inv_cell_size)));
        return g;
    }

    SURGE_HD Index cell_count() const {
        Index n = 1;
        for (int a = 0; a < Dim; ++a) n *= dims[a];
        return n;
    }

    // floor, not a cast: a cast truncates toward zero and would put x = -0.3 cells into cell 0.
    // Clamping keeps escaped particles searchable: it is monotone and never separates two
    // particles closer than a cell by more than one cell.
    SURGE_HD std::array<Index, Dim> coords(const Vec<Dim>& x) const {
        std::array<Index, Dim> c;
        for (int a = 0; a < Dim; ++a) {
            const Real s = std::floor((x[a] - origin[a]) * inv_cell_size);
            // !(s > 0) also catches NaN, whose cast to an integer would index outside the grid.
            c[a] = !(s > 0) ? 0 : (s >= Real(dims[a] - 1) ? dims[a] - 1 : static_cast<Index>(s));
        }
        return c;
    }

    SURGE_HD Index linear(const std::array<Index, Dim>& c) const {
        Index k = c[Dim - 1];
        for (int a = Dim - 2; a >= 0; --a) k = k * dims[a] + c[a];
        return k;
    }

    SURGE_HD Index cell_of(const Vec<Dim>& x) const { return linear(coords(x)); }
};

}  // namespace surge
