// SPDX-License-Identifier: BSD-3-Clause
// Fluid particles as a structure of arrays, with a permutation to keep them in cell order.
#pragma once

#include <cstdint>
#include <vector>

#include "core/vec.hpp"
#include "neighbours/cell_grid.hpp"

namespace surge {

// Element k of a becomes a[order[k]]. Every per-particle array follows the fluid's sort with it.
template <class T>
void reorder(std::vector<T>& a, const std::vector<Index>& order) {
    std::vector<T> sorted(a.size());
    const Index n = static_cast<Index>(order.size());
#pragma omp parallel for schedule(static)
    for (Index k = 0; k < n; ++k) sorted[k] = a[order[k]];
    a.swap(sorted);
}

// Keeps the elements with keep[i] true, in order.
template <class T>
void retain(std::vector<T>& a, const std::vector<char>& keep) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (keep[i]) a[n++] = a[i];
    a.resize(n);
}

template <int Dim>
struct FluidParticles {
    std::vector<Vec<Dim>> x;   // position [m]
    std::vector<Vec<Dim>> v;   // velocity [m/s]
    std::vector<Real> rho;     // density [kg/m^3]
    std::vector<Real> p;       // pressure [Pa]
    std::vector<Real> m;       // mass [kg]
    std::vector<std::int64_t> id;
    std::vector<std::uint8_t> free_surface;  // flagged at the last density update

    Index size() const { return static_cast<Index>(x.size()); }

    template <class A>
    void archive(A& a) {
        a(x, v, rho, p, m, id, free_surface);
    }

    void push_back(const Vec<Dim>& xi, Real rhoi, Real mi) {
        x.push_back(xi);
        v.push_back(Vec<Dim>::Zero());
        rho.push_back(rhoi);
        p.push_back(0.0);
        m.push_back(mi);
        id.push_back(static_cast<std::int64_t>(id.size()));
        free_surface.push_back(0);
    }

    // Keeps the particles with keep[i] true, in order.
    void keep_only(const std::vector<char>& keep) {
        retain(x, keep);
        retain(v, keep);
        retain(rho, keep);
        retain(p, keep);
        retain(m, keep);
        retain(id, keep);
        retain(free_surface, keep);
    }

    // Reorders every array so that particle k becomes order[k].
    void permute(const std::vector<Index>& order) {
        reorder(x, order);
        reorder(v, order);
        reorder(rho, order);
        reorder(p, order);
        reorder(m, order);
        reorder(id, order);
        reorder(free_surface, order);
    }
};

// Particles that kernel sums run over (fluid and ghosts), stored in cell order.
template <int Dim>
struct SourceBlock {
    std::vector<Vec<Dim>> x;
    std::vector<Vec<Dim>> v;
    std::vector<Real> rho;
    std::vector<Real> p;
    std::vector<Real> m;
    std::vector<Real> p_rho2;  // p / rho^2 [m^5/(kg s^2)]
    std::vector<Index> body;   // -1 for fluid, else the wall body whose ghost this is

    void resize(std::size_t n) {
        p_rho2.resize(n);
        x.resize(n);
        v.resize(n);
        rho.resize(n);
        p.resize(n);
        m.resize(n);
        body.resize(n);
    }
};

}  // namespace surge
