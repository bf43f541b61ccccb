// SPDX-License-Identifier: BSD-3-Clause
// The surge command line: `surge run SCENE [--output DIR] [--overwrite | --resume] [--set key=value ...]`.
// Exit codes: 0 completed, 1 the machine failed the run (a disk full, say), 2 bad input (refused
// before any work), 3 stopped unstable, 130 / 143 interrupted by SIGINT / SIGTERM (resumable).
#include <CLI/CLI.hpp>
#include <omp.h>

#include <iostream>

#include "app/stop_signals.hpp"
#include "core/error.hpp"
#include "io/build_id.hpp"
#include "scene/scene.hpp"
#include "solver/run_scene.hpp"
#include "surge_version.hpp"

int main(int argc, char** argv) {
    CLI::App app{"surge: weakly compressible SPH for free-surface flows"};
    app.set_version_flag("--version", std::string("surge ") + SURGE_VERSION);
    app.require_subcommand(1);

    CLI::App* run = app.add_subcommand("run", "run a scene file and write its results folder");
    std::string scene_file;
    std::string output;
    bool overwrite = false;
    bool resume = false;
    bool force = false;
    bool no_particles = false;
    bool profile = false;
    int threads = 0;
    int checkpoint_every = 10;
    std::vector<std::string> overrides;
    surge::Device device = surge::Device::cpu;
    surge::Precision precision = surge::Precision::fp64;
    run->add_option("scene", scene_file, "scene file (.toml), e.g. scenes/dam_break_obstacle_2d.toml")->required();
    run->add_option("-o,--output", output, "results folder (default: results/<scene name>)");
    run->add_flag("--overwrite", overwrite, "replace an earlier run's results in the output folder");
    run->add_flag("--resume", resume,
                  "continue the interrupted (or shorter) run in the output folder from its checkpoint; "
                  "the scene and --set options must be the same, except end_time");
    run->add_option("--set", overrides, "override a scene key, e.g. --set particle_spacing=0.002 (repeatable)");
    run->add_option("--threads", threads, "OpenMP threads (default: OMP_NUM_THREADS or all cores)")
        ->check(CLI::Range(1, 4096));
    run->add_option("--checkpoint-every", checkpoint_every,
                    "write a checkpoint every N output intervals (0: only when interrupted and at the end)")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    run->add_flag("--force", force, "run even when the memory estimate exceeds the memory available");
    run->add_flag("--no-particles", no_particles, "write measurements only, no particle files");
    run->add_flag("--profile", profile, "print the wall time of each phase of the time loop at the end");
    run->add_option("--device", device,
                    "where the time steps run: cpu (the engine), cuda (the device pipeline on an NVIDIA GPU; "
                    "baseline physics), host (the device pipeline on the CPU, to check it without a GPU; slow)")
        ->transform(CLI::CheckedTransformer(std::map<std::string, surge::Device>{
            {"cpu", surge::Device::cpu}, {"cuda", surge::Device::cuda}, {"host", surge::Device::host}}))
        ->capture_default_str();
    run->add_option("--precision", precision,
                    "arithmetic of the device pipeline's pair terms: fp64, or fp32 (positions and state stay FP64)")
        ->transform(CLI::CheckedTransformer(std::map<std::string, surge::Precision>{
            {"fp64", surge::Precision::fp64}, {"fp32", surge::Precision::fp32}}))
        ->capture_default_str();

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // Every bad command line is bad input: exit 2, whatever CLI11's own code (--help is 0).
        return app.exit(e) == 0 ? 0 : 2;
    }

    try {
        const surge::Scene scene = surge::read_scene(scene_file, overrides);
        if (threads > 0) omp_set_num_threads(threads);
        const surge::StopSignals signals;
        surge::RunOptions opts;
        opts.output = output.empty() ? std::filesystem::path("results") / scene.name : std::filesystem::path(output);
        opts.overwrite = overwrite;
        opts.resume = resume;
        opts.force = force;
        opts.write_particles = !no_particles;
        opts.log = &std::cout;
        opts.profile = profile;
        opts.checkpoint_every = checkpoint_every;
        opts.device = device;
        opts.precision = precision;
        opts.build_id = surge::executable_build_id();
        opts.stop_signal = [&signals] { return signals.received(); };
        surge::run_scene(scene, opts);
        std::cout << "results in " << opts.output.string() << "\n";
        return 0;
    } catch (const surge::InputError& e) {
        std::cerr << "surge: error: " << e.what() << "\n";
        return 2;
    } catch (const surge::InstabilityError& e) {
        std::cerr << "surge: " << e.what() << "\n";
        return 3;
    } catch (const surge::Interrupted& e) {
        std::cerr << "surge: " << e.what() << "\n";
        return 128 + e.signal;
    } catch (const std::exception& e) {
        std::cerr << "surge: error: " << e.what() << "\n";
        return 1;
    }
}
