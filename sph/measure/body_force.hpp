// SPDX-License-Identifier: BSD-3-Clause
// Force of the fluid on a solid body, from the wall-particle interactions (Newton's third law):
//
//   F_body = - sum_i m_i [ sum_{g in ghosts of the body} a_ig  +  sum_{w in wall particles of the body} a_LJ(i, w) ]
//
// a_ig is everything a ghost adds to fluid particle i's momentum equation (pressure, viscosity), the
// same pair physics the solver applies. Sign: positive Fx pushes the body towards +x. In 2D the masses
// are per metre of span, so F is in N per metre of span.
#pragma once

#include <omp.h>

#include <vector>

#include "measure/fluid_view.hpp"
#include "solver/fluid_rates.hpp"

namespace surge {

// The weight of each fluid particle's contribution: none, for the body's whole force.
struct Unweighted {
    template <class V>
    SURGE_HD V operator()(const V&, const V& contribution) const { return contribution; }
};

template <int Dim>
struct BodyForce {
    Index body;        // index in the simulation's bodies
    Box<Dim> reach;    // the body's box grown by the support radius: only fluid in it can touch the body

    // What fluid particle i adds to the force: -m_i times its interactions with the body's ghosts and
    // wall particles (zero outside reach). wall_body[j] is the body of wall particle j.
    template <class PhysicsT>
    SURGE_HD Vec<Dim> contribution(const PhysicsT& phys, const FluidView<Dim>& f, const Neighbourhood<Dim>& nb,
                                   const Index* wall_body, Index i) const {
        const Vec<Dim>& x_i = f.x[i];
        if (!in_reach(x_i)) return Vec<Dim>::Zero();
        const double support2 = phys.kernel.support_radius() * phys.kernel.support_radius();
        const ParticleRef<Dim> p_i = particle_ref(x_i, f.v[i], f.rho[i], f.p[i]);
        FluidRates<Dim> acc;
        nb.source_cells.for_each_candidate(x_i, [&](Index j) {
            if (nb.sources.body[j] != body) return;
            const Vec<Dim> r_ij = x_i - nb.sources.x[j];
            const double r2 = r_ij.squaredNorm();
            if (r2 < support2) phys.pair(acc, make_pair(phys, p_i, nb.sources, j, r_ij, r2));
        });
        nb.wall_cells.for_each_candidate(x_i, [&](Index j) {
            if (wall_body[j] != body) return;
            const Vec<Dim> r_ij = x_i - nb.wall_x[j];
            acc.dv_dt += phys.wall_force.acceleration(r_ij, r_ij.squaredNorm());
        });
        return -(f.m[i] * acc.dv_dt);
    }

    // `sim` must be refreshed (its ghosts, and the sources that hold them, belong to the current state). The contributions
    // are evaluated in parallel and summed in particle order, as one thread would: a particle out of reach
    // adds an exact zero, so only those in reach are kept, each thread its own in order.
    // weight(x_i, contribution) is what particle i adds: its contribution itself, or a sensor's share of
    // it (measure/wall_force_sensor.hpp).
    template <class Sim, class Weight = Unweighted>
    Vec<Dim> read(const Sim& sim, const Weight& weight = {}) const {
        const FluidView<Dim> f = view_of(sim.fluid(), sim.fluid_cells());
        const Neighbourhood<Dim> nb = sim.body_neighbourhood();
        const Index* wall_body = sim.walls().body.data();
        std::vector<std::vector<Vec<Dim>>> found(omp_get_max_threads());
#pragma omp parallel
        {
            std::vector<Vec<Dim>>& mine = found[omp_get_thread_num()];
#pragma omp for schedule(static)
            for (Index i = 0; i < f.n; ++i)
                if (in_reach(f.x[i])) mine.push_back(weight(f.x[i], contribution(sim.physics(), f, nb, wall_body, i)));
        }
        Vec<Dim> force = Vec<Dim>::Zero();
        for (const auto& part : found)  // the static schedule's ranges, in thread order: particle order
            for (const Vec<Dim>& F : part) force += F;
        return force;
    }

    SURGE_HD bool in_reach(const Vec<Dim>& x_i) const {
        for (int a = 0; a < Dim; ++a)  // written as Box::contains is, so a NaN position is outside too
            if (!(x_i[a] >= reach.lo[a] && x_i[a] <= reach.hi[a])) return false;
        return true;
    }
};

}  // namespace surge
