// SPDX-License-Identifier: BSD-3-Clause
// What a fluid particle's neighbour loop reads: kernel-sum sources (fluid and ghosts) and Type I wall
// particles, each stored in cell order with its cell list. A view of plain pointers, so one loop body
// reads the host's vectors and the device pipeline's arrays alike.
#pragma once

#include <cstdint>

#include "boundaries/wall_geometry.hpp"
#include "neighbours/cell_list.hpp"
#include "neighbours/cell_ranges.hpp"
#include "particles/fluid_particles.hpp"

namespace surge {

// The source block's fields (particles/fluid_particles.hpp), slot by slot.
template <int Dim>
struct SourceView {
    const Vec<Dim>* x;
    const Vec<Dim>* v;
    const Real* rho;
    const Real* p;
    const Real* m;
    const Real* p_rho2;
    const Index* body;
};

template <int Dim>
SourceView<Dim> view_of(const SourceBlock<Dim>& s) {
    return {s.x.data(), s.v.data(), s.rho.data(), s.p.data(), s.m.data(), s.p_rho2.data(), s.body.data()};
}

// What an on-face sensor reads (measure/pressure_sensor.hpp), in parts, each with its cell list: the
// combined source block; or, over Verlet lists, the fluid view and the block of ghosts and dummies
// (solver/listed_sources.hpp).
template <int Dim>
struct FaceSources {
    SourceView<Dim> src[2];
    CellRanges<Dim> cells[2];
    int parts = 1;
};

template <int Dim>
struct Neighbourhood {
    SourceView<Dim> sources;
    CellRanges<Dim> source_cells;
    const Vec<Dim>* wall_x;  // sorted in wall_cells order
    CellRanges<Dim> wall_cells;
};

// The same over Verlet lists (solver/verlet_lists.hpp, solver/listed_sources.hpp): fluid i's fluid
// neighbours are its row's slots of the fluid view, its ghosts and dummies are found in the boundary's cells.
template <int Dim>
struct ListedNeighbourhood {
    SourceView<Dim> fluid;     // slot i: fluid particle i
    SourceView<Dim> boundary;  // ghosts and dummies, in boundary_cells' order
    const Index* row_start;    // fluid i's row: neighbours[row_start[i] .. row_start[i + 1])
    const Index* neighbours;
    const Index* row_reach;    // row_reach[i]: one past the largest neighbour of rows 0 .. i
    const std::uint8_t* near_walls;  // 0: fluid i cannot reach a ghost, dummy or wall particle (skips their searches)
    CellRanges<Dim> boundary_cells;  // its slot k is the boundary view's k
    const Vec<Dim>* wall_x;
    CellRanges<Dim> wall_cells;
    const Index* wall_row_start = nullptr;  // set: fluid i's Type I wall particles are wall_neighbours[wall_row_start[i] ..
    const Index* wall_neighbours = nullptr; // wall_row_start[i + 1]) (solver/verlet_lists.hpp), else searched by wall_cells
};

// f(j) for each Type I wall particle j that may lie within the wall force's reach of fluid particle i
// (slot i_slot) at x: the wall cells around x, or i's wall row where the lists hold one. Either way the
// wall particles come in ascending order, the row's being those of the cells within reach.
template <int Dim, class F>
SURGE_HD void for_each_wall_candidate(const Neighbourhood<Dim>& nb, Index, const Vec<Dim>& x, F&& f) {
    nb.wall_cells.for_each_candidate(x, f);
}

template <int Dim, class F>
SURGE_HD void for_each_wall_candidate(const ListedNeighbourhood<Dim>& nb, Index i_slot, const Vec<Dim>& x, F&& f) {
    if (!nb.wall_row_start) return nb.wall_cells.for_each_candidate(x, f);
    for (Index e = nb.wall_row_start[i_slot]; e < nb.wall_row_start[i_slot + 1]; ++e) f(nb.wall_neighbours[e]);
}

template <int Dim>
Neighbourhood<Dim> neighbourhood_of(const SourceBlock<Dim>& sources, const CellList<Dim>& source_cells,
                                    const WallParticles<Dim>& walls, const CellList<Dim>& wall_cells) {
    return {view_of(sources), source_cells.ranges(), walls.x.data(), wall_cells.ranges()};
}

}  // namespace surge
