// SPDX-License-Identifier: BSD-3-Clause
// From a scene to particles: fluid on a lattice with hydrostatic density, solid bodies, wall particles.
#pragma once

#include <string>
#include <vector>

#include "boundaries/wall_geometry.hpp"
#include "eos/tait.hpp"
#include "particles/fluid_particles.hpp"
#include "scene/scene.hpp"

namespace surge {

template <int Dim>
struct InitialState {
    FluidParticles<Dim> fluid;
    std::vector<SolidBody<Dim>> bodies;  // the tank first, then the obstacles in scene order
    WallParticles<Dim> walls;            // Type I, empty unless the scene asks for them
    WallParticles<Dim> dummies;          // Adami et al. 2012 wall dummies, empty unless the scene asks
    Real dummy_volume = 0;               // their volume V_w = dx^Dim [m^Dim]
    Box<Dim> domain;                     // what the cell grid must cover, ghosts and walls included
    std::vector<std::string> notes;      // what the log should tell the user about the set-up
};

template <int Dim>
InitialState<Dim> build_initial_state(const Scene& scene, const Tait& eos);

template <int Dim>
Vec<Dim> to_vec(const Point& p) {
    Vec<Dim> v;
    for (int a = 0; a < Dim; ++a) v[a] = p[a];
    return v;
}

}  // namespace surge
