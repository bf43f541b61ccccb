// SPDX-License-Identifier: BSD-3-Clause
// The measurements a scene declares, as the functions that read them: what MeasurementSet samples on
// the host, and what a device pipeline samples where the state is. sample_values() lays the values out
// as MeasurementSet writes them: the front, the pressures, each body's force (Dim components), the
// gauges, the velocity probes.
#pragma once

#include <algorithm>
#include <optional>
#include <vector>

#include "measure/body_force.hpp"
#include "measure/gauge_reader.hpp"
#include "measure/pressure_sensor.hpp"
#include "measure/surge_front.hpp"
#include "measure/velocity_probe.hpp"
#include "measure/wall_force_sensor.hpp"
#include "measure/water_gauge.hpp"

namespace surge {

template <int Dim>
struct SamplePlan {
    std::optional<SurgeFrontParams> front;
    std::vector<PressureSensor<Dim>> pressure;
    std::vector<WallForceSensor<Dim>> wall_force;  // the pressure sensors that read the wall's force
    std::vector<BodyForce<Dim>> forces;
    std::vector<WaterGauge<Dim>> gauges;
    std::vector<VelocityProbe<Dim>> velocity;

};

// The plan's values from a refreshed host simulation (its sources and ghosts of the current state); `gauges` is the plan's gauges as a GaugeReader.
template <class Sim, int Dim = Sim::Dim>
void sample_values(const Sim& sim, const SamplePlan<Dim>& plan, GaugeReader<Dim>& gauges, std::vector<double>& out) {
    const auto& kernel = sim.physics().kernel;
    const FluidView<Dim> f = view_of(sim.fluid(), sim.fluid_cells());
    out.clear();
    if (plan.front) out.push_back(surge_front(f, *plan.front));
    for (const auto& p : plan.pressure)
        out.push_back(p.wall_force >= 0 ? plan.wall_force[p.wall_force].read(sim)
                      : p.on_face       ? p.read_on_face(kernel, sim.face_sources())
                                        : p.read(kernel, f));
    for (const auto& b : plan.forces) {
        const Vec<Dim> F = b.read(sim);
        for (int a = 0; a < Dim; ++a) out.push_back(F[a]);
    }
    gauges.read(kernel, f, out);
    for (const auto& v : plan.velocity) out.push_back(v.read(kernel, f));
}

}  // namespace surge
