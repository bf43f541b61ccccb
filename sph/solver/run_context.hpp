// SPDX-License-Identifier: BSD-3-Clause
// What the run loop is given about a scene (RunContext), what it carries across a checkpoint
// (LoopProgress), and small facts about the process it reports.
#pragma once

#include <sys/resource.h>

#include <csignal>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "io/checkpoint.hpp"
#include "measure/diagnostics.hpp"
#include "measure/measurement_set.hpp"
#include "solver/escape_check.hpp"

namespace surge {

template <int Dim>
struct RunContext {
    Box<Dim> tank;
    std::vector<Box<Dim>> obstacles;
    DiagnosticsParams diagnostics;
    EscapeParams escape;
    double density_band;        // [-] a density outside (1 -/+ band) rho0 means the run has broken
    double max_speed;           // [m/s] c0: a particle faster than sound means the run has broken
    double min_dt;              // [s] a step below this means the run has collapsed
    std::string engine_version;
    CheckpointIdentity identity;
};

// Where the loop stood at a checkpoint, beside the solver's own state (Simulation::archive).
struct LoopProgress {
    double next_output = 0;  // [s]
    long outputs = 0;
    long lost = 0;
    long initial_particles = 0;
    std::optional<double> initial_energy;  // [J] at the first output
    double wall_s = 0;                     // [s] of the time loop over all segments, up to the checkpoint
    int segments = 1;
    MeasurementMarks measurements;
    std::uint64_t diagnostics_bytes = 0;
    std::vector<double> snapshot_times;  // [s] of particles/particles_*.vtp

    template <class A>
    void archive(A& a) {
        a(next_output, outputs, lost, initial_particles, initial_energy, wall_s, segments, measurements,
          diagnostics_bytes, snapshot_times);
    }
};

inline const char* signal_name(int signal) { return signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : "a signal"; }

inline long peak_memory_kb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss;
}

inline std::string duration(double s) {
    char b[32];
    if (s < 120) std::snprintf(b, sizeof b, "%.0f s", s);
    else if (s < 7200) std::snprintf(b, sizeof b, "%.1f min", s / 60);
    else std::snprintf(b, sizeof b, "%.1f h", s / 3600);
    return b;
}

}  // namespace surge
