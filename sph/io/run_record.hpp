// SPDX-License-Identifier: BSD-3-Clause
// run.json: what was run, how big and how long (keys in docs/results-layout.md).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace surge {

struct RunRecord {
    std::string scene;
    std::string engine_version;
    double resolution_m = 0;   // particle spacing [m]
    long particles = 0;        // fluid particles at the start
    long particles_lost = 0;   // splashes that left an open tank and were removed
    long steps = 0;
    double end_time_s = 0;
    double wall_s = 0;
    double particle_steps_per_s = 0;
    int threads = 1;
    long peak_memory_kb = 0;
    std::string status = "completed";  // or "stopped: <reason>"
    std::vector<std::string> measurements;
};

void write_run_record(const std::filesystem::path& file, const RunRecord& r);

}  // namespace surge
