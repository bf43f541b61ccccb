// SPDX-License-Identifier: BSD-3-Clause
// The surge command line: `surge run SCENE [--output DIR] [--overwrite] [--set key=value ...]`.
#include <CLI/CLI.hpp>
#include <omp.h>

#include <iostream>

#include "core/error.hpp"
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
    bool no_particles = false;
    bool profile = false;
    int threads = 0;
    std::vector<std::string> overrides;
    run->add_option("scene", scene_file, "scene file (.toml), e.g. scenes/dam_break_obstacle_2d.toml")
        ->required()
        ->check(CLI::ExistingFile);
    run->add_option("-o,--output", output, "results folder (default: results/<scene name>)");
    run->add_flag("--overwrite", overwrite, "replace an earlier run's results in the output folder");
    run->add_option("--set", overrides, "override a scene key, e.g. --set particle_spacing=0.002 (repeatable)");
    run->add_option("--threads", threads, "OpenMP threads (default: OMP_NUM_THREADS or all cores)")
        ->check(CLI::PositiveNumber);
    run->add_flag("--no-particles", no_particles, "write measurements only, no particle files");
    run->add_flag("--profile", profile, "print the wall time of each phase of the time loop at the end");

    CLI11_PARSE(app, argc, argv);

    try {
        const surge::Scene scene = surge::read_scene(scene_file, overrides);
        if (threads > 0) omp_set_num_threads(threads);
        surge::RunOptions opts;
        opts.output = output.empty() ? std::filesystem::path("results") / scene.name : std::filesystem::path(output);
        opts.overwrite = overwrite;
        opts.write_particles = !no_particles;
        opts.log = &std::cout;
        opts.profile = profile;
        surge::run_scene(scene, opts);
        std::cout << "results in " << opts.output.string() << "\n";
        return 0;
    } catch (const surge::InputError& e) {
        std::cerr << "surge: error: " << e.what() << "\n";
        return 2;
    } catch (const surge::InstabilityError& e) {
        std::cerr << "surge: " << e.what() << "\n";
        return 3;
    }
}
