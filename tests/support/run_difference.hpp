// SPDX-License-Identifier: BSD-3-Clause
// How far two runs of the same scene differ: what the tests of options that change only the order of
// the sums (pairs once, Verlet lists) compare against the default.
#pragma once

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "scene/scene.hpp"
#include "solver/run_scene.hpp"
#include "support/csv.hpp"
#include "support/paths.hpp"
#include "support/run_files.hpp"

namespace surge::test {

// A scene run on `threads` threads into a fresh folder `name`, its final particles written.
inline std::filesystem::path run_with_particles(const std::string& name, const char* scene,
                                                const std::vector<std::string>& overrides, int threads) {
    RunOptions o;
    o.output = fresh_output(name);
    o.write_particles = true;
    o.build_id = "test-build";
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    run_scene(read_scene(source(scene), overrides), o);
    omp_set_num_threads(before);
    return o.output;
}

// The final particles file holds the state to the bit (the CSVs print 9 digits).
inline std::string final_particles(const std::filesystem::path& run) {
    return read_file(run / "particles" / "particles_000001.vtp");
}

// Largest |a - b| of every measurement column over the run, relative to the column's largest |value|
// (infinite where one run has a nan, a dry sensor, that the other has not).
inline double worst_relative_difference(const std::filesystem::path& a, const std::filesystem::path& b) {
    double worst = 0;
    for (const auto& [name, text] : measurements(b)) {
        const Table x = read_csv(a / "measurements" / name);
        const Table y = read_csv(b / "measurements" / name);
        EXPECT_EQ(x.header, y.header) << name;
        for (std::size_t c = 1; c < y.header.size() && c < x.header.size(); ++c) {
            const auto &u = x.columns[c], &w = y.columns[c];
            EXPECT_EQ(u.size(), w.size()) << name << " " << y.header[c];
            double scale = 0, diff = 0;
            for (std::size_t r = 0; r < std::min(u.size(), w.size()); ++r) {
                if (std::isnan(u[r]) != std::isnan(w[r])) return INFINITY;
                if (std::isnan(w[r])) continue;
                scale = std::max(scale, std::abs(w[r]));
                diff = std::max(diff, std::abs(u[r] - w[r]));
            }
            if (scale > 0) worst = std::max(worst, diff / scale);
        }
    }
    return worst;
}

}  // namespace surge::test
