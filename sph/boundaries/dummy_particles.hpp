// SPDX-License-Identifier: BSD-3-Clause
// Wall dummy particles of the generalised wall boundary (Adami, Hu & Adams 2012): a lattice filling
// each solid to the kernel support behind its closed faces. They carry the pressure the fluid
// extrapolates onto them (boundaries/wall_pressure_adami.hpp) and enter every kernel sum as sources.
#pragma once

#include "boundaries/wall_geometry.hpp"

namespace surge {

// Layers of spacing ~dx (the solid's extent divided into whole cells per axis, so the first layer is
// half a cell behind each face) behind every closed face, as deep as a fluid particle half a cell in
// front of the face can reach (`reach`, the kernel support): layer centres closer than reach - d/2
// behind the face. None behind an open face (the tank's top).
template <int Dim>
WallParticles<Dim> make_dummy_particles(const std::vector<SolidBody<Dim>>& bodies, Real dx, Real reach);

}  // namespace surge
