// SPDX-License-Identifier: BSD-3-Clause
// The water gauges of a scene read on the host with every thread (measure/water_gauge.hpp): each gauge
// samples some 10^3 points a step, one thread's worth of serial time when read gauge by gauge. The
// points of all gauges are listed once; each sample finds every point's kernel sum S in parallel, then
// adds each gauge's S dz in the order of its points, as WaterGauge::read does: the same bits.
#pragma once

#include <vector>

#include "measure/water_gauge.hpp"

namespace surge {

template <int Dim>
class GaugeReader {
public:
    GaugeReader() = default;

    template <class Kernel>
    GaugeReader(const Kernel& kernel, const std::vector<WaterGauge<Dim>>& gauges) {
        first_.push_back(0);
        for (const WaterGauge<Dim>& g : gauges) {
            g.for_each_point(kernel, [&](const Vec<Dim>& x) { points_.push_back(x); });
            first_.push_back(static_cast<Index>(points_.size()));
            dz_.push_back(g.step(kernel));
        }
        S_.resize(points_.size());
    }

    // Appends each gauge's H [m] to out.
    template <class Kernel>
    void read(const Kernel& kernel, const FluidView<Dim>& f, std::vector<double>& out) {
        const Index n = static_cast<Index>(points_.size());
        // Interleaved chunks: the wet points lie at the bottom of each gauge.
#pragma omp parallel for schedule(static, 32)
        for (Index k = 0; k < n; ++k) S_[k] = sample_point(kernel, f, points_[k]).kernel_sum;
        for (std::size_t g = 0; g < dz_.size(); ++g) {
            double H = 0;
            for (Index k = first_[g]; k < first_[g + 1]; ++k) H += S_[k] * dz_[g];
            out.push_back(H);
        }
    }

private:
    std::vector<Vec<Dim>> points_;  // every gauge's points, gauge after gauge [m]
    std::vector<Index> first_;      // gauge g's points are [first_[g], first_[g + 1])
    std::vector<double> dz_;        // gauge g's step [m]
    std::vector<double> S_;         // the last sample's kernel sum at each point [-]
};

}  // namespace surge
