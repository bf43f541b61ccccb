// SPDX-License-Identifier: BSD-3-Clause
// The fluid as a measurement reads it: its fields in cell order and their cell list, as plain pointers,
// so one measurement function reads the host's vectors and the device pipeline's arrays alike.
#pragma once

#include "neighbours/cell_list.hpp"
#include "neighbours/cell_ranges.hpp"
#include "particles/fluid_particles.hpp"

namespace surge {

template <int Dim>
struct FluidView {
    const Vec<Dim>* x;
    const Vec<Dim>* v;
    const Real* rho;
    const Real* p;
    const Real* m;
    Index n;
    CellRanges<Dim> cells;  // indexes the fields directly (the fluid is kept in cell order)
};

template <int Dim>
FluidView<Dim> view_of(const FluidParticles<Dim>& f, const CellList<Dim>& cells) {
    return {f.x.data(), f.v.data(), f.rho.data(), f.p.data(), f.m.data(), f.size(), cells.ranges()};
}

}  // namespace surge
