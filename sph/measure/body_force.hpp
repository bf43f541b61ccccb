// SPDX-License-Identifier: BSD-3-Clause
// Force of the fluid on a solid body, from the wall-particle interactions (Newton's third law):
//
//   F_body = - sum_i m_i [ sum_{g in ghosts of the body} a_ig  +  sum_{w in wall particles of the body} a_LJ(i, w) ]
//
// a_ig is everything a ghost adds to fluid particle i's momentum equation (pressure, viscosity), the
// same pair physics the solver applies. Sign: positive Fx pushes the body towards +x. In 2D the masses
// are per metre of span, so F is in N per metre of span.
#pragma once

#include "solver/fluid_rates.hpp"

namespace surge {

template <int Dim>
struct BodyForce {
    Index body;        // index in the simulation's bodies
    Box<Dim> reach;    // the body's box grown by the support radius: only fluid in it can touch the body

    // `sim` must be refreshed (its sources and ghosts belong to the current state).
    template <class Sim>
    Vec<Dim> read(const Sim& sim) const {
        const auto& f = sim.fluid();
        const auto& phys = sim.physics();
        const auto& src = sim.sources();
        const SourceView<Dim> src_view = view_of(src);
        const auto& walls = sim.walls();
        const double support2 = phys.kernel.support_radius() * phys.kernel.support_radius();
        Vec<Dim> force = Vec<Dim>::Zero();
        for (Index i = 0; i < f.size(); ++i) {
            if (!reach.contains(f.x[i])) continue;
            const ParticleRef<Dim> p_i = particle_ref(f, i);
            FluidRates<Dim> acc;
            sim.source_cells().for_each_candidate(f.x[i], [&](Index j) {
                if (src.body[j] != body) return;
                const Vec<Dim> r_ij = f.x[i] - src.x[j];
                const double r2 = r_ij.squaredNorm();
                if (r2 < support2) phys.pair(acc, make_pair(phys, p_i, src_view, j, r_ij, r2));
            });
            sim.wall_cells().for_each_candidate(f.x[i], [&](Index j) {
                if (walls.body[j] != body) return;
                const Vec<Dim> r_ij = f.x[i] - walls.x[j];
                acc.dv_dt += phys.wall_force.acceleration(r_ij, r_ij.squaredNorm());
            });
            force -= f.m[i] * acc.dv_dt;
        }
        return force;
    }
};

}  // namespace surge
