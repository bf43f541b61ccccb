// SPDX-License-Identifier: BSD-3-Clause
// The speed-up from A to B threads (default 1 to 2) within one run: the time loop switches between the
// two thread counts every few hundred steps, and each B segment's time per step is set against the mean
// of the A segments on either side of it. On a shared machine whose speed drifts over seconds (a cloud
// VM, this project's 2-core one), runs taken one after the other measure the drift as much as the
// threads; neighbouring segments of one run see nearly the same machine (bench/README.md).
//
//   build/bench/surge_thread_scaling SCENE [--set key=value ...] [--threads A,B] [--segment-steps N]
//                                    [--warm-up-steps W] [--output DIR] [--overwrite]
//
// The run is surge's own (run_scene: every measurement sampled, no particle files); its end_time decides
// how many segments there are. The first W steps of each segment are left out of its time (the caches
// the other thread count left behind). Prints every segment, then the median of the speed-ups with their
// quartiles and range.
#include <CLI/CLI.hpp>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <vector>

#include "core/error.hpp"
#include "scene/scene.hpp"
#include "solver/run_scene.hpp"

namespace {

struct Segment {
    int threads = 0;
    long steps = 0;     // timed steps
    double time_s = 0;  // their wall time
    double per_step() const { return time_s / steps; }
};

double quantile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    const double at = q * (v.size() - 1);
    const std::size_t k = static_cast<std::size_t>(at);
    return k + 1 < v.size() ? v[k] + (at - k) * (v[k + 1] - v[k]) : v[k];
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"surge_thread_scaling: the speed-up between two thread counts within one run"};
    std::string scene_file, output = "results/bench_thread_scaling";
    std::vector<std::string> overrides;
    std::vector<int> threads{1, 2};
    long segment_steps = 200, warm_up = 10;
    app.add_option("scene", scene_file, "scene file (.toml)")->required();
    app.add_option("--set", overrides, "override a scene key (repeatable), as surge run's --set");
    app.add_option("--threads", threads, "the two thread counts A,B")->delimiter(',')->expected(2)->capture_default_str();
    app.add_option("--segment-steps", segment_steps, "steps per segment")->capture_default_str()->check(CLI::Range(2L, 1000000L));
    app.add_option("--warm-up-steps", warm_up, "steps at the start of each segment left out of its time")
        ->capture_default_str()->check(CLI::NonNegativeNumber);
    bool overwrite = false;
    app.add_option("-o,--output", output, "results folder of the run")->capture_default_str();
    app.add_flag("--overwrite", overwrite, "replace an earlier run's results in the output folder");
    CLI11_PARSE(app, argc, argv);
    if (warm_up >= segment_steps) {
        std::cerr << "surge_thread_scaling: error: --warm-up-steps (" << warm_up << ") must be below --segment-steps ("
                  << segment_steps << ")\n";
        return 2;
    }
    if (threads[0] < 1 || threads[1] < 1) {
        std::cerr << "surge_thread_scaling: error: --threads expects two counts of at least 1\n";
        return 2;
    }

    std::error_code ec;
    if (!overwrite && std::filesystem::exists(output, ec) && !std::filesystem::is_empty(output, ec)) {
        std::cerr << "surge_thread_scaling: error: --output " << output
                  << ": the folder is not empty; pass --overwrite to replace an earlier run's results, or choose another folder\n";
        return 2;
    }

    std::vector<Segment> segments;
    try {
        const surge::Scene scene = surge::read_scene(scene_file, overrides);
        surge::RunOptions opts;
        opts.output = output;
        opts.overwrite = overwrite;
        opts.write_particles = false;
        opts.checkpoint_every = 0;
        // Polled after every step: the time since the last poll is one whole pass of the loop (sampling,
        // the step, the guard rails). The thread count changes between steps, outside any parallel region.
        using Clock = std::chrono::steady_clock;
        auto last = Clock::now();
        long step = 0;
        omp_set_num_threads(threads[0]);
        segments.push_back({threads[0]});
        opts.stop_signal = [&] {
            const auto now = Clock::now();
            const long in_segment = step++ % segment_steps;
            if (in_segment >= warm_up) {
                segments.back().time_s += std::chrono::duration<double>(now - last).count();
                ++segments.back().steps;
            }
            if (in_segment + 1 == segment_steps) {
                const int next = threads[segments.size() % 2];
                omp_set_num_threads(next);
                segments.push_back({next});
            }
            last = Clock::now();
            return 0;
        };
        surge::run_scene(scene, opts);
    } catch (const std::exception& e) {
        std::cerr << "surge_thread_scaling: error: " << e.what() << "\n";
        return 2;
    }
    if (segments.back().steps < segment_steps - warm_up) segments.pop_back();  // the run ended inside it

    std::printf("%-8s %8s %6s %12s\n", "segment", "threads", "steps", "us/step");
    for (std::size_t k = 0; k < segments.size(); ++k)
        std::printf("%-8zu %8d %6ld %12.1f\n", k, segments[k].threads, segments[k].steps, 1e6 * segments[k].per_step());
    std::vector<double> speed_up;  // each B segment against the mean of its two A neighbours
    for (std::size_t k = 1; k + 1 < segments.size(); k += 2)
        speed_up.push_back(0.5 * (segments[k - 1].per_step() + segments[k + 1].per_step()) / segments[k].per_step());
    if (speed_up.empty()) {
        std::cerr << "surge_thread_scaling: error: the run made fewer than three whole segments of " << segment_steps
                  << " steps; raise end_time or lower --segment-steps\n";
        return 2;
    }
    std::printf("speed-up %d -> %d threads over %zu segment pairs: median %.3f (quartiles %.3f-%.3f, range %.3f-%.3f)\n",
                threads[0], threads[1], speed_up.size(), quantile(speed_up, 0.5), quantile(speed_up, 0.25),
                quantile(speed_up, 0.75), quantile(speed_up, 0.0), quantile(speed_up, 1.0));
    return 0;
}
