// SPDX-License-Identifier: BSD-3-Clause
// The device pipeline (sph/device/) run on the CPU's backend gives what the CPU engine gives, to the
// bit: its cell lists and ghosts, and whole runs' measurements (sampled by the pipeline, every step),
// resumed runs included. The CUDA
// backend swaps only the primitives (memory, launch, sort, scan, reduce) under the same code; its
// agreement with the CPU is bench/gpu_check's to measure on a GPU.
#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <sstream>

#include "core/error.hpp"
#include "device/backend_host.hpp"
#include "device/device_cell_list.hpp"
#include "device/device_ghosts.hpp"
#include "device/make_cuda_pipeline.hpp"
#include "scene/scene.hpp"
#include "solver/run_scene.hpp"
#include "support/paths.hpp"
#include "support/run_files.hpp"

namespace surge {
namespace {

using test::measurements;
using test::read_file;

// Equal measurement files, or the first line where each file differs (not the whole files).
void expect_same_measurements(const std::filesystem::path& run, const std::filesystem::path& ref) {
    const auto a = measurements(run), b = measurements(ref);
    ASSERT_EQ(a.size(), b.size());
    for (const auto& [name, text] : b) {
        ASSERT_TRUE(a.count(name)) << name << " missing from " << run;
        if (a.at(name) == text) continue;
        std::istringstream x(a.at(name)), y(text);
        std::string lx, ly;
        int line = 1;
        while (std::getline(x, lx) && std::getline(y, ly) && lx == ly) ++line;
        ADD_FAILURE() << name << " differs from line " << line << ":\n  " << lx << "\n  " << ly << " (reference)";
    }
}

RunOptions options(const std::string& name, Device device, Precision precision = Precision::fp64) {
    RunOptions o;
    o.output = test::fresh_output(name);
    o.write_particles = false;
    o.build_id = "test-build";
    o.device = device;
    o.precision = precision;
    return o;
}

template <int Dim>
std::vector<Vec<Dim>> random_points(int n, const Vec<Dim>& lo, const Vec<Dim>& hi, unsigned seed) {
    std::mt19937 rng(seed);
    std::vector<Vec<Dim>> x(n);
    for (auto& p : x)
        for (int a = 0; a < Dim; ++a) p[a] = std::uniform_real_distribution<double>(lo[a], hi[a])(rng);
    return x;
}

template <int Dim>
void expect_same_cells(const std::vector<Vec<Dim>>& x, const CellGrid<Dim>& grid) {
    CellList<Dim> host;
    host.build(grid, x);
    DeviceCellList<HostBackend, Dim> device;
    device.build(grid, x.data(), static_cast<Index>(x.size()));
    EXPECT_EQ(device.order, host.order());
    EXPECT_EQ(device.cell_start, host.cell_start());
    // Candidate sequences of a few probes, inside the box and beside it.
    for (const Vec<Dim>& probe : random_points<Dim>(50, grid.origin, grid.origin + Vec<Dim>::Constant(0.5), 7)) {
        std::vector<Index> a, b;
        host.for_each_candidate(probe, [&](Index k) { a.push_back(k); });
        device.ranges.for_each_candidate(probe, [&](Index k) { b.push_back(k); });
        EXPECT_EQ(a, b);
    }
}

TEST(DevicePipeline, CellListIsTheHostCellList) {
    // The box of occupied cells is a corner of the grid; many cells are empty.
    const CellGrid<2> g2 = CellGrid<2>::covering(Vec<2>(0, 0), Vec<2>(1, 0.6), 0.04);
    expect_same_cells<2>(random_points<2>(3000, Vec<2>(0.1, 0.05), Vec<2>(0.45, 0.3), 1), g2);
    const CellGrid<3> g3 = CellGrid<3>::covering(Vec<3>(0, 0, 0), Vec<3>(0.5, 0.4, 0.6), 0.06);
    expect_same_cells<3>(random_points<3>(4000, Vec<3>(0.0, 0.1, 0.0), Vec<3>(0.3, 0.4, 0.2), 2), g3);
    expect_same_cells<2>({}, g2);  // no particles: an empty box, no candidates
}

TEST(DevicePipeline, GhostsAreTheHostGhostsInTheirOrder) {
    // A tank with an obstacle on its floor: plane, corner and obstacle-face ghosts.
    std::vector<SolidBody<2>> bodies(2);
    bodies[0] = {"tank", {Vec<2>(0, 0), Vec<2>(0.6, 0.4)}, true, std::vector<bool>(4, true)};
    bodies[1] = {"block", {Vec<2>(0.3, 0), Vec<2>(0.33, 0.05)}, false, std::vector<bool>(4, true)};
    bodies[0].closed_faces[3] = false;  // open top
    GhostMaker<2> maker{mirror_planes(bodies), 0.02, GhostVelocity::mirrored};
    FluidParticles<2> f;
    for (const Vec<2>& x : random_points<2>(4000, Vec<2>(0.001, 0.001), Vec<2>(0.599, 0.399), 3))
        if (!bodies[1].box.contains(x)) f.push_back(x, 1000, 0.01);
    for (Index i = 0; i < f.size(); ++i) f.v[i] = Vec<2>(0.1 * i / f.size(), -0.2);
    Ghosts<2> host;
    maker.make(f, host);
    DeviceGhosts<HostBackend, 2> device(maker);
    device.make(f.x.data(), f.v.data(), f.size());
    ASSERT_GT(host.size(), 300);
    ASSERT_EQ(device.size, host.size());
    EXPECT_EQ(device.x, host.x);
    EXPECT_EQ(device.v, host.v);
    EXPECT_EQ(device.source, host.source);
    EXPECT_EQ(device.body, host.body);
}

class PipelineOnHost : public ::testing::TestWithParam<test::SceneCase> {};

TEST_P(PipelineOnHost, WritesTheEnginesMeasurementsToTheBit) {
    const test::SceneCase& c = GetParam();
    const Scene s = read_scene(test::source(c.scene), c.overrides);
    const RunOptions cpu = options(std::string("pipeline_cpu_") + c.name, Device::cpu);
    const RunOptions host = options(std::string("pipeline_host_") + c.name, Device::host);
    run_scene(s, cpu);
    const RunSummary r = run_scene(s, host);
    EXPECT_GT(r.steps, 100);
    expect_same_measurements(host.output, cpu.output);
    EXPECT_NE(read_file(host.output / "run.json").find("\"device\": \"host\""), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, PipelineOnHost,
    ::testing::Values(
        // every-step sampling: pressure sensors on the obstacle and the wall, the obstacle's force
        test::SceneCase{"default_2d", "scenes/dam_break_obstacle_2d.toml", {"particle_spacing=0.008", "end_time=0.15"}},
        // 3D corners of the tank and the column, velocity probes, force on the column
        test::SceneCase{"tall_3d", "scenes/tall_column_3d.toml", {"particle_spacing=0.05", "end_time=0.15"}},
        // the modern preset: Adami wall dummies, sensors on the faces, delta-SPH, artificial viscosity
        test::SceneCase{"modern_2d", "scenes/dam_break_obstacle_2d_modern.toml", {"particle_spacing=0.008", "end_time=0.15"}},
        test::SceneCase{"modern_3d", "scenes/tall_column_3d_modern.toml", {"particle_spacing=0.05", "end_time=0.15"}},
        // the predictor-corrector, and a Shepard filter every 7 steps
        test::SceneCase{"plain_pc", "tests/scenes/plain_dam_break_2d.toml", {"end_time=0.08"}},
        test::SceneCase{"modern_shepard", "scenes/dam_break_obstacle_2d_modern.toml",
                        {"particle_spacing=0.008", "end_time=0.1", "density_reinitialisation.every=7"}}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(DevicePipeline, ResumedOnTheHostPipelineWritesTheUninterruptedRun) {
    const Scene s = read_scene(test::source("scenes/dam_break_obstacle_2d.toml"),
                               {"particle_spacing=0.008", "end_time=0.1", "output_interval=0.01"});
    const RunOptions whole = options("pipeline_resume_whole", Device::host);
    run_scene(s, whole);
    RunOptions parts = options("pipeline_resume_parts", Device::host);
    auto n = std::make_shared<long>(0);
    parts.stop_signal = [n] { return ++*n >= 150 ? SIGTERM : 0; };
    EXPECT_THROW(run_scene(s, parts), Interrupted);
    parts.stop_signal = nullptr;
    parts.resume = true;
    run_scene(s, parts);
    expect_same_measurements(parts.output, whole.output);
}

// The time the surge front first reaches each of `at` [m], from a run's surge_front.csv.
std::vector<double> arrival_times(const std::filesystem::path& run, const std::vector<double>& at) {
    std::ifstream in(run / "measurements" / "surge_front.csv");
    std::string line;
    std::getline(in, line);
    std::vector<double> t(at.size(), -1);
    while (std::getline(in, line)) {
        const double time = std::stod(line), x = std::stod(line.substr(line.find(',') + 1));
        for (std::size_t k = 0; k < at.size(); ++k)
            if (t[k] < 0 && x >= at[k]) t[k] = time;
    }
    return t;
}

TEST(DevicePipeline, Fp32PairArithmeticKeepsTheFrontArrivalTimesWithinOnePercent) {
    const Scene s = read_scene(test::source("scenes/dam_break_obstacle_2d.toml"), {"particle_spacing=0.008", "end_time=0.15"});
    const RunOptions fp64 = options("pipeline_fp64", Device::host);
    const RunOptions fp32 = options("pipeline_fp32", Device::host, Precision::fp32);
    run_scene(s, fp64);
    run_scene(s, fp32);
    // FP32 is FP32: the measurements differ in their last digits ...
    EXPECT_NE(measurements(fp32.output), measurements(fp64.output));
    // ... and the front arrives where FP64's does within 1 % of its time (the front is a maximum over
    // particles, so it jumps when one joins: its arrival times are the smooth thing to compare).
    const std::vector<double> at{0.16, 0.2, 0.24, 0.28, 0.29};
    const std::vector<double> t64 = arrival_times(fp64.output, at), t32 = arrival_times(fp32.output, at);
    for (std::size_t k = 0; k < at.size(); ++k) {
        ASSERT_GT(t64[k], 0) << "the FP64 front never reached x = " << at[k] << " m";
        EXPECT_NEAR(t32[k], t64[k], 0.01 * t64[k]) << "x = " << at[k] << " m";
    }
    EXPECT_NE(read_file(fp32.output / "run.json").find("\"precision\": \"fp32\""), std::string::npos);
}

std::string refusal(const Scene& s, const RunOptions& o) {
    try {
        run_scene(s, o);
    } catch (const InputError& e) {
        EXPECT_FALSE(std::filesystem::exists(o.output)) << "a refused run touched " << o.output;
        return e.what();
    }
    return "(not refused)";
}

TEST(DevicePipeline, RefusesWhatItDoesNotRunBeforeTouchingAnyFile) {
    const Scene molteni = read_scene(test::source("scenes/dam_break_obstacle_2d_modern.toml"),
                                     {"particle_spacing=0.02", "density_diffusion.model=molteni_colagrossi_2009"});
    const std::string terms = refusal(molteni, options("pipeline_refused_molteni", Device::host));
    EXPECT_NE(terms.find("dam_break_obstacle_2d_modern.toml"), std::string::npos) << terms;
    EXPECT_NE(terms.find("density_diffusion"), std::string::npos) << terms;

    const Scene wendland = read_scene(test::source("scenes/dam_break_obstacle_2d.toml"), {"kernel.type=wendland_c2"});
    EXPECT_NE(refusal(wendland, options("pipeline_refused_wendland", Device::host)).find("kernel.type"), std::string::npos);

    const Scene two_step = read_scene(test::source("scenes/dam_break_obstacle_2d.toml"), {"time_stepping.scheme=two_step_verlet"});
    const std::string scheme = refusal(two_step, options("pipeline_refused_two_step", Device::host));
    EXPECT_NE(scheme.find("key 'time_stepping.scheme'"), std::string::npos) << scheme;

    const Scene lists = read_scene(test::source("scenes/dam_break_obstacle_2d.toml"), {"neighbours.search=verlet_lists"});
    const std::string search = refusal(lists, options("pipeline_refused_lists", Device::host));
    EXPECT_NE(search.find("key 'neighbours.search'"), std::string::npos) << search;

    const Scene shifted = read_scene(test::source("scenes/dam_break_obstacle_2d_modern.toml"), {"shifting.model=lind_2012"});
    const std::string shift = refusal(shifted, options("pipeline_refused_shifting", Device::host));
    EXPECT_NE(shift.find("[shifting]"), std::string::npos) << shift;

    const Scene plain = read_scene(test::source("scenes/dam_break_obstacle_2d.toml"));
    EXPECT_NE(refusal(plain, options("pipeline_refused_fp32", Device::cpu, Precision::fp32)).find("--precision fp32"),
              std::string::npos);
    // Without CUDA in the build, or without a device on the machine, --device cuda says which.
    std::string why;
    if (!cuda_available(why)) {
        EXPECT_NE(refusal(plain, options("pipeline_refused_cuda", Device::cuda)).find(why), std::string::npos);
    }
}

}  // namespace
}  // namespace surge
