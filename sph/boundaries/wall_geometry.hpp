// SPDX-License-Identifier: BSD-3-Clause
// Solid walls as axis-aligned boxes: the tank (fluid inside) and obstacles (fluid outside).
// From them come the mirror planes of the ghost particles and the Type I wall particles.
#pragma once

#include <string>
#include <vector>

#include "core/vec.hpp"
#include "neighbours/cell_grid.hpp"

namespace surge {

template <int Dim>
struct Box {
    Vec<Dim> lo;
    Vec<Dim> hi;
    bool contains(const Vec<Dim>& x) const { return (x.array() >= lo.array()).all() && (x.array() <= hi.array()).all(); }
};

// A wall plane x[axis] = position with the fluid on the side `side` (+1: larger x[axis]).
// A bounded plane (an obstacle face) mirrors only particles whose projection lies on the face.
template <int Dim>
struct MirrorPlane {
    int axis;
    Real position;
    Real side;
    bool bounded;
    Box<Dim> face;   // extent of the face (used when bounded)
    Index body;      // 0 the tank, k the k-th obstacle

    // Distance of x in front of the plane (negative behind it).
    SURGE_HD Real distance(const Vec<Dim>& x) const { return side * (x[axis] - position); }

    SURGE_HD bool covers(const Vec<Dim>& x) const {
        if (!bounded) return true;
        for (int b = 0; b < Dim; ++b)
            if (b != axis && (x[b] < face.lo[b] || x[b] > face.hi[b])) return false;
        return true;
    }
};

template <int Dim>
struct SolidBody {
    std::string name;
    Box<Dim> box;
    bool fluid_inside;  // true for the tank
    std::vector<bool> closed_faces;  // 2*Dim entries, face 2a low and 2a+1 high of axis a
};

// Wall planes of all bodies; the tank's open faces get none.
template <int Dim>
std::vector<MirrorPlane<Dim>> mirror_planes(const std::vector<SolidBody<Dim>>& bodies);

// Type I wall particles: a lattice of spacing ~dx on every closed face, offset dx/2 into the solid,
// so that the first fluid layer (dx/2 in front of the wall) sits at r0 = dx from them and feels no
// force at rest.
template <int Dim>
struct WallParticles {
    std::vector<Vec<Dim>> x;
    std::vector<Index> body;
};

template <int Dim>
WallParticles<Dim> make_wall_particles(const std::vector<SolidBody<Dim>>& bodies, Real dx);

}  // namespace surge
