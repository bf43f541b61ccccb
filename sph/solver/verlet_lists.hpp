// SPDX-License-Identifier: BSD-3-Clause
// [neighbours] search = "verlet_lists": the fluid's neighbour lists with a skin (neighbours/neighbour_list.hpp),
// kept from one build while every fluid particle stays within skin / 2 of where it was then:
//
//   build at x^b:  row i = { fluid j : |x_i^b - x_j^b| < 2h + skin },  the fluid sorted into cell order of x^b
//   a rate pass at x:  if max_i |x_i - x_i^b| >= skin / 2, build again at x;  else read the rows
//
// Between builds the fluid is not re-sorted and its cell list is x^b's; the cell grid is made for a
// search radius of 2h + skin, so every search of radius 2h over that list (measurements, the wall
// pressure, the density filter) still finds all its particles at the moved positions. Ghosts and wall
// dummies are not listed: their set changes with the fluid's positions, so they are searched by
// cells at every pass (solver/listed_sources.hpp), and only by the particles that were within 2h + skin
// of the solid at the build (boundaries/solid_distance.hpp): the others cannot reach a wall source
// before the next build, and skip the wall searches; nor can they come within 2h of a wall, so only the
// particles near the walls are mirrored into ghosts while the lists hold. With the Type I wall particles
// given (ListedWalls), the lists also hold each particle's wall particles within the wall force's reach
// + skin, ascending, the order in which the wall-cell search meets them.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "boundaries/solid_distance.hpp"
#include "neighbours/neighbour_list.hpp"

namespace surge {

// The Type I wall particles (sorted into the cell order `cells` indexes) and the reach of their force:
// with x set, the lists also hold each particle's wall particles within reach + skin.
template <int Dim>
struct ListedWalls {
    const Vec<Dim>* x = nullptr;
    CellRanges<Dim> cells{};
    Real reach = 0;  // [m]
};

template <int Dim>
class VerletLists {
public:
    // support = 2h [m]; skin [m] > 0; half: rows hold j > i only (pairs evaluated once).
    VerletLists(Real support, Real skin, bool half) : support_(support), skin_(skin), half_(half) {}

    Real list_radius() const { return support_ + skin_; }  // [m], also the cell grid's search radius
    Real skin() const { return skin_; }
    bool valid() const { return valid_; }
    bool half() const { return half_; }  // rows hold j > i only
    void invalidate() { valid_ = false; }
    long builds() const { return builds_; }

    // True while the lists stand for positions x: built for as many particles, none moved skin / 2 since.
    bool hold_for(const std::vector<Vec<Dim>>& x) const {
        if (!valid_ || x.size() != x_built_.size()) return false;
        const Index n = static_cast<Index>(x.size());
        Real moved2 = 0;
#pragma omp parallel for schedule(static) reduction(max : moved2)
        for (Index i = 0; i < n; ++i) moved2 = std::max(moved2, (x[i] - x_built_[i]).squaredNorm());
        return moved2 < 0.25 * skin_ * skin_;
    }

    // Rows for positions x, stored in the cell order `cells` indexes, and which particles lie near the
    // walls of `bodies`.
    void build(const std::vector<Vec<Dim>>& x, const CellRanges<Dim>& cells, const std::vector<SolidBody<Dim>>& bodies,
               const ListedWalls<Dim>& walls = {}) {
        x_built_ = x;
        rebuild(cells, bodies, walls);
        valid_ = true;
        ++builds_;
    }

    // The rows of the last build again (after a checkpoint restored x^b): the same rows, no build counted.
    void rebuild(const CellRanges<Dim>& cells, const std::vector<SolidBody<Dim>>& bodies, const ListedWalls<Dim>& walls = {}) {
        const Index n = static_cast<Index>(x_built_.size());
        near_walls_.resize(n);
#pragma omp parallel for schedule(static)
        for (Index i = 0; i < n; ++i) near_walls_[i] = distance_to_solid(bodies, x_built_[i]) < list_radius();
        near_wall_particles_.clear();
        for (Index i = 0; i < n; ++i)
            if (near_walls_[i]) near_wall_particles_.push_back(i);
        if (half_) list_.build(x_built_.data(), n, cells, list_radius(), [](Index i, Index j) { return j > i; });
        else list_.build(x_built_.data(), n, cells, list_radius(), [](Index, Index) { return true; });
        has_wall_rows_ = walls.x != nullptr;
        if (has_wall_rows_)
            wall_list_.build(x_built_.data(), n, walls.x, walls.cells, walls.reach + skin_, [](Index, Index) { return true; });
    }

    const NeighbourList<Dim>& list() const { return list_; }
    // Row i: the wall particles within their force's reach + skin of x_i^b, ascending; null without them.
    const NeighbourList<Dim>* wall_list() const { return has_wall_rows_ ? &wall_list_ : nullptr; }
    const std::uint8_t* near_walls() const { return near_walls_.data(); }  // 1: within 2h + skin of the solid at the build
    const std::vector<Index>& near_wall_particles() const { return near_wall_particles_; }  // those, ascending
    // While the lists hold, every other particle stays farther than this from the solid [m]: it moved less
    // than skin / 2 (distance_to_solid changes no faster than the position).
    Real wall_clearance() const { return support_ + 0.5 * skin_; }
    const std::vector<Vec<Dim>>& built_at() const { return x_built_; }  // x^b, in the fluid's order

    // A checkpoint keeps x^b: a resumed run builds the same rows from it and rebuilds when the
    // uninterrupted run would.
    template <class A>
    void archive(A& a) {
        a(valid_, x_built_);
    }

private:
    Real support_, skin_;
    bool half_;
    bool valid_ = false;
    long builds_ = 0;
    std::vector<Vec<Dim>> x_built_;
    std::vector<std::uint8_t> near_walls_;
    std::vector<Index> near_wall_particles_;
    NeighbourList<Dim> list_;
    bool has_wall_rows_ = false;
    NeighbourList<Dim> wall_list_;
};

}  // namespace surge
