// SPDX-License-Identifier: BSD-3-Clause
// How a scene is run: where results go and what the run prints.
#pragma once

#include <filesystem>
#include <ostream>

namespace surge {

struct RunOptions {
    std::filesystem::path output;  // results folder
    bool overwrite = false;        // replace an earlier run's results in `output`
    bool write_particles = true;   // particles/*.vtp at each output interval
    std::ostream* log = nullptr;   // progress lines; null: silent
    bool profile = false;          // print the wall time of each phase at the end (to log)
};

struct RunSummary {
    double wall_s = 0;
    long steps = 0;
    long particles = 0;
    double particle_steps_per_s = 0;
    long peak_memory_kb = 0;
    int threads = 1;
};

}  // namespace surge
