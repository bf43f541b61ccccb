// SPDX-License-Identifier: BSD-3-Clause
// The measurements a scene declares, sampled during the run at their own interval (not only at
// output times) and written as measurements/<name>.csv (docs/results-layout.md).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/csv_series.hpp"
#include "measure/sample_plan.hpp"
#include "solver/initial_state.hpp"
#include "scene/scene.hpp"

namespace surge {

// Where the measurement files stood at a checkpoint: the next sampling time and each CSV's length.
struct MeasurementMarks {
    double next_sample = 0;
    std::vector<std::uint64_t> bytes;

    template <class A>
    void archive(A& a) {
        a(next_sample, bytes);
    }
};

template <class Sim>
class MeasurementSet {
public:
    static constexpr int Dim = Sim::Dim;

    // With `resume`, the files of the run continued are kept up to their marks and appended to.
    MeasurementSet(const Scene& scene, const Sim& sim, const std::filesystem::path& folder,
                   const MeasurementMarks* resume = nullptr)
        : interval_(scene.measurements.sampling_interval) {
        if (resume) next_ = resume->next_sample;
        const MeasurementSpec& spec = scene.measurements;
        const double h = sim.physics().kernel.h;
        if (spec.surge_front) {
            plan_.front = SurgeFrontParams{*spec.surge_front, 0.0, sim.physics().kernel.support_radius(), scene.particle_spacing};
            add(resume, folder, "surge_front", {"x_front [m]"});
        }
        if (!spec.pressure.empty()) {
            std::vector<std::string> cols;
            for (const PressureSensorSpec& p : spec.pressure) {
                // Walls that carry the pressure (Adami dummies) are read on the face itself.
                const double offset = sim.dummies().x.empty() ? h : 0.0;
                plan_.pressure.push_back(PressureSensor<Dim>::at(p, offset, scene.density, scene.gravity));
                if (p.reading == PressureReading::wall_force) {
                    const std::optional<SensorFace> face = sensor_face(scene, p);  // the scene's check found it
                    if (!face) throw std::logic_error("pressure sensor " + p.name + ": no wall face");
                    plan_.pressure.back().wall_force = static_cast<int>(plan_.wall_force.size());
                    plan_.wall_force.push_back(
                        WallForceSensor<Dim>::at(to_vec<Dim>(p.point), *face, h, sim.physics().kernel.support_radius()));
                }
                cols.push_back(p.name + " [Pa]");
            }
            add(resume, folder, "pressure", cols);
        }
        for (const std::string& name : spec.force_bodies) {
            const auto& bodies = sim.bodies();
            for (std::size_t k = 0; k < bodies.size(); ++k)
                if (bodies[k].name == name && !bodies[k].fluid_inside) {
                    Box<Dim> reach = bodies[k].box;
                    reach.lo.array() -= sim.physics().kernel.support_radius();
                    reach.hi.array() += sim.physics().kernel.support_radius();
                    plan_.forces.push_back(BodyForce<Dim>{static_cast<Index>(k), reach});
                }
        }
        if (!plan_.forces.empty()) {
            // One body per file column set: Fx, Fy (, Fz); several bodies get their name as a prefix.
            std::vector<std::string> cols;
            const char* axis[] = {"Fx", "Fy", "Fz"};
            for (const std::string& name : spec.force_bodies)
                for (int a = 0; a < Dim; ++a)
                    cols.push_back((spec.force_bodies.size() > 1 ? name + "_" : std::string()) + axis[a] + " [N]");
            add(resume, folder, "force", cols);
        }
        if (!spec.gauges.empty()) {
            std::vector<std::string> cols;
            for (const GaugeSpec& g : spec.gauges) {
                WaterGauge<Dim> gauge;
                for (int a = 0; a < Dim - 1; ++a) gauge.base[a] = g.position[a];
                gauge.base[Dim - 1] = 0.0;
                gauge.top = scene.tank_size[Dim - 1];
                plan_.gauges.push_back(gauge);
                cols.push_back(g.name + " [m]");
            }
            add(resume, folder, "gauges", cols);
            gauge_reader_ = GaugeReader<Dim>(sim.physics().kernel, plan_.gauges);
        }
        if (!spec.velocity.empty()) {
            std::vector<std::string> cols;
            for (const VelocityProbeSpec& v : spec.velocity) {
                VelocityProbe<Dim> probe;
                for (int a = 0; a < Dim; ++a) probe.point[a] = v.point[a];
                probe.component = v.component;
                plan_.velocity.push_back(probe);
                cols.push_back(v.name + " [m/s]");
            }
            add(resume, folder, "velocity", cols);
        }
    }

    // Samples when due. The simulation must be refreshed: measurements read its current ghosts. A
    // simulation whose state is on a device samples there (DeviceSimulation::sample).
    void sample(Sim& sim) {
        if (sim.time() + 1e-12 < next_) return;
        next_ += interval_;
        if (next_ <= sim.time()) next_ = sim.time() + interval_;
        if constexpr (requires { sim.sample(plan_, values_); }) sim.sample(plan_, values_);
        else sample_values(sim, plan_, gauge_reader_, values_);
        const double t = sim.time();
        std::size_t k = 0, v = 0;
        auto write = [&](std::size_t count) {
            if (count == 0) return;
            series_[k++].row(t, std::vector<double>(values_.begin() + v, values_.begin() + v + count));
            v += count;
        };
        write(plan_.front ? 1 : 0);
        write(plan_.pressure.size());
        write(Dim * plan_.forces.size());
        write(plan_.gauges.size());
        write(plan_.velocity.size());
    }

    void flush() {
        for (CsvSeries& s : series_) s.flush();
    }

    const std::vector<std::string>& files() const { return files_; }

    MeasurementMarks marks() {
        MeasurementMarks m{next_, {}};
        for (CsvSeries& s : series_) m.bytes.push_back(s.bytes());
        return m;
    }

private:
    void add(const MeasurementMarks* resume, const std::filesystem::path& folder, const std::string& name, const std::vector<std::string>& columns) {
        std::optional<std::uint64_t> at;
        if (resume) {
            if (series_.size() >= resume->bytes.size()) throw InputError("the checkpoint lists fewer measurement files than the scene has");
            at = resume->bytes[series_.size()];
        }
        series_.emplace_back(folder / "measurements" / (name + ".csv"), columns, at);
        files_.push_back("measurements/" + name + ".csv");
    }

    double interval_;
    double next_ = 0;
    SamplePlan<Dim> plan_;
    GaugeReader<Dim> gauge_reader_;  // the plan's gauges, read on every thread
    std::vector<CsvSeries> series_;
    std::vector<std::string> files_;
    std::vector<double> values_;
};

}  // namespace surge
