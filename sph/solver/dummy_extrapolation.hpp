// SPDX-License-Identifier: BSD-3-Clause
// The Adami wall dummies' fields (boundaries/wall_pressure_adami.hpp) on the host, from whichever view of
// the fluid a neighbour search keeps: the combined source block (solver/source_assembly.hpp) or, over
// Verlet lists, the fluid's own arrays with their cell list (solver/simulation.hpp).
#pragma once

#include <omp.h>

#include "boundaries/wall_pressure_adami.hpp"

namespace surge {

// Every dummy's fields on the host, from the fluid slots of src over its cell list: put(w, fields) for
// dummy w at x_w[w], w < n, one dummy per iteration on every thread (put must write w's own place only).
template <int Dim, class Kernel, class Put>
void extrapolate_dummies(const Kernel& kernel, const Tait& eos, const WallPressureAdami2012<Dim>& wall_pressure,
                         const SourceView<Dim>& src, const CellRanges<Dim>& cells, const Vec<Dim>* x_w, Index n, Real V_w,
                         Put&& put) {
#pragma omp parallel for schedule(static)
    for (Index w = 0; w < n; ++w) put(w, dummy_fields(eos, wall_pressure.pressure_at(kernel, src, cells, x_w[w]), V_w));
}

}  // namespace surge
