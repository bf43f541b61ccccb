// SPDX-License-Identifier: BSD-3-Clause
// What a fluid particle's neighbour loop reads: kernel-sum sources (fluid and ghosts) and Type I wall
// particles, each stored in cell order with its cell list.
#pragma once

#include "boundaries/wall_geometry.hpp"
#include "neighbours/cell_list.hpp"
#include "particles/fluid_particles.hpp"

namespace surge {

template <int Dim>
struct Neighbourhood {
    const SourceBlock<Dim>& sources;
    const CellList<Dim>& source_cells;
    const WallParticles<Dim>& walls;  // sorted in wall_cells order
    const CellList<Dim>& wall_cells;
};

}  // namespace surge
