// SPDX-License-Identifier: BSD-3-Clause
// How a scene is run: where results go, what the run prints, and how it is stopped and continued.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace surge {

// Where the time steps run: the CPU engine (Simulation), or the device pipeline (device/pipeline.hpp)
// on an NVIDIA GPU, or the same pipeline on the CPU ("host": for checking it where no GPU is; slow).
enum class Device { cpu, host, cuda };
// The arithmetic of the device pipeline's pair terms; positions, r_ij and the state stay FP64.
enum class Precision { fp64, fp32 };

const char* name_of(Device d);
const char* name_of(Precision p);

struct RunOptions {
    std::filesystem::path output;  // results folder
    bool overwrite = false;        // replace an earlier run's results in `output`
    bool resume = false;           // continue the run in `output` from its checkpoint
    bool force = false;            // run even when the memory estimate exceeds what is available
    bool write_particles = true;   // particles/*.vtp at each output interval
    std::ostream* log = nullptr;   // progress lines; null: silent
    bool profile = false;          // print the wall time of each phase at the end (to log)
    int checkpoint_every = 10;
    Device device = Device::cpu;
    Precision precision = Precision::fp64;     // a checkpoint every this many output intervals (0: only at interruption and end)
    std::string build_id = "unknown";  // the engine binary a checkpoint must come from (io/build_id.hpp)
    // Polled after every step: a signal number (SIGINT, SIGTERM) when the run is to stop, else 0.
    std::function<int()> stop_signal;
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
