// SPDX-License-Identifier: BSD-3-Clause
// A Simulation's particles (fluid, then Type I walls, then Adami wall dummies) as an output snapshot.
#pragma once

#include "io/snapshot.hpp"

namespace surge {

template <class Sim>
Snapshot snapshot_of(const Sim& sim) {
    constexpr int Dim = Sim::Dim;
    const auto& f = sim.fluid();
    const auto& w = sim.walls();
    const auto& eos = sim.physics().eos;
    Snapshot s;
    s.time = sim.time();
    const std::size_t n = f.x.size() + w.x.size();
    s.position.reserve(n);
    s.velocity.reserve(n);
    auto pad = [](const auto& v) {
        std::array<double, 3> a{0, 0, 0};
        for (int k = 0; k < Dim; ++k) a[k] = v[k];
        return a;
    };
    for (std::size_t i = 0; i < f.x.size(); ++i) {
        s.position.push_back(pad(f.x[i]));
        s.velocity.push_back(pad(f.v[i]));
        s.density.push_back(f.rho[i]);
        s.pressure.push_back(f.p[i]);
        s.kind.push_back(static_cast<std::int32_t>(f.free_surface[i] ? ParticleKind::free_surface : ParticleKind::fluid));
        s.id.push_back(f.id[i]);
    }
    const std::int64_t first_wall_id = static_cast<std::int64_t>(f.x.size());
    for (std::size_t k = 0; k < w.x.size(); ++k) {
        s.position.push_back(pad(w.x[k]));
        s.velocity.push_back({0, 0, 0});
        s.density.push_back(eos.params.reference_density);
        s.pressure.push_back(0.0);
        s.kind.push_back(static_cast<std::int32_t>(ParticleKind::wall));
        s.id.push_back(first_wall_id + static_cast<std::int64_t>(k));
    }
    const auto& d = sim.dummies();
    const std::int64_t first_dummy_id = first_wall_id + static_cast<std::int64_t>(w.x.size());
    for (std::size_t k = 0; k < d.x.size(); ++k) {
        s.position.push_back(pad(d.x[k]));
        s.velocity.push_back({0, 0, 0});
        const Index slot = sim.dummy_slot(static_cast<Index>(k));
        s.density.push_back(sim.dummy_block().rho[slot]);
        s.pressure.push_back(sim.dummy_block().p[slot]);
        s.kind.push_back(static_cast<std::int32_t>(ParticleKind::wall));
        s.id.push_back(first_dummy_id + static_cast<std::int64_t>(k));
    }
    return s;
}

}  // namespace surge
