// SPDX-License-Identifier: BSD-3-Clause
// The measurements a scene declares, sampled during the run at their own interval (not only at
// output times) and written as measurements/<name>.csv.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "io/csv_series.hpp"
#include "measure/surge_front.hpp"
#include "scene/scene.hpp"

namespace surge {

template <class Sim>
class MeasurementSet {
public:
    MeasurementSet(const Scene& scene, const Sim& sim, const std::filesystem::path& folder)
        : interval_(scene.measurements.sampling_interval) {
        const auto& spec = scene.measurements;
        if (spec.surge_front) {
            front_ = SurgeFrontParams{*spec.surge_front, 0.0, sim.physics().kernel.support_radius(),
                                      scene.particle_spacing};
            add(folder, "surge_front", {"x_front [m]"});
        }
    }

    // Samples when due; call once per step with the state at the start of the step.
    void sample(const Sim& sim) {
        if (sim.time() + 1e-12 < next_) return;
        next_ += interval_;
        if (next_ <= sim.time()) next_ = sim.time() + interval_;
        std::size_t k = 0;
        if (front_) series_[k++].row(sim.time(), {surge_front(sim.fluid(), sim.fluid_cells(), *front_)});
    }

    void flush() {
        for (CsvSeries& s : series_) s.flush();
    }

    const std::vector<std::string>& files() const { return files_; }

private:
    void add(const std::filesystem::path& folder, const std::string& name, const std::vector<std::string>& columns) {
        series_.emplace_back(folder / "measurements" / (name + ".csv"), columns);
        files_.push_back("measurements/" + name + ".csv");
    }

    double interval_;
    double next_ = 0;
    std::optional<SurgeFrontParams> front_;
    std::vector<CsvSeries> series_;
    std::vector<std::string> files_;
};

}  // namespace surge
