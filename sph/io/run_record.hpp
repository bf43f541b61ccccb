// SPDX-License-Identifier: BSD-3-Clause
// run.json: what was run, how big, how long, and where it stands (keys in docs/results-layout.md).
// Written when the run starts, at every output interval and at the end.
#pragma once

#include <filesystem>
#include <optional>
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
    double end_time_s = 0;     // simulated time reached [s]
    double wall_s = 0;
    double particle_steps_per_s = 0;
    int threads = 1;
    std::string device = "cpu";      // where the steps ran: "cpu", "cuda" or "host" (the device pipeline on the CPU)
    std::string precision = "fp64";  // the pair arithmetic
    long peak_memory_kb = 0;
    std::optional<long> neighbour_list_builds;  // [neighbours] search = "verlet_lists": builds in this segment
    std::string status = "running";  // "running", "completed", "unstable" or "interrupted"
    std::string stop_reason;         // why it is unstable or interrupted
    int segments = 1;                // 1 + the times it was resumed
    std::optional<double> checkpoint_time_s;  // [s] the last checkpoint's simulated time
    long pid = 0;                    // the process running it, and its host
    std::string host;
    std::vector<std::string> measurements;
};

// Replaces the file atomically (a temporary, then a rename), so a reader never sees half of it.
void write_run_record(const std::filesystem::path& file, const RunRecord& r);

// The fields --resume needs back from a run.json this engine wrote: status, pid, host.
struct RunStatus {
    std::string status;
    long pid = 0;
    std::string host;
};
std::optional<RunStatus> read_run_status(const std::filesystem::path& file);

// This machine's host name, as run.json records it.
std::string this_host();

}  // namespace surge
