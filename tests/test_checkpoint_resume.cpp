// SPDX-License-Identifier: BSD-3-Clause
// A run interrupted and resumed writes what the uninterrupted run writes, byte for byte; a run that
// must not be continued (completed, unstable, another scene, another build) is refused with the reason.
#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <iterator>
#include <map>

#include "core/error.hpp"
#include "scene/scene.hpp"
#include "solver/run_scene.hpp"
#include "support/paths.hpp"
#include "support/run_files.hpp"
#include "support/vtp.hpp"

namespace surge {
namespace {

using test::measurements;
using test::read_file;

RunOptions options(const std::string& name, int checkpoint_every = 10) {
    RunOptions o;
    o.output = test::fresh_output(name);
    o.write_particles = false;
    o.checkpoint_every = checkpoint_every;
    o.build_id = "test-build";
    return o;
}

// Stops the run with SIGTERM after `steps` steps of this segment.
std::function<int()> stop_after(long steps) {
    auto n = std::make_shared<long>(0);
    return [n, steps] { return ++*n >= steps ? SIGTERM : 0; };
}

void run_interrupted(const Scene& s, RunOptions o, long steps) {
    o.stop_signal = stop_after(steps);
    try {
        run_scene(s, o);
        FAIL() << "the run was not interrupted";
    } catch (const Interrupted& e) {
        EXPECT_EQ(e.signal, SIGTERM);
        EXPECT_NE(std::string(e.what()).find("--resume"), std::string::npos) << e.what();
    }
    EXPECT_NE(read_file(o.output / "run.json").find("\"status\": \"interrupted\""), std::string::npos);
}

class Resume : public ::testing::TestWithParam<test::SceneCase> {};

TEST_P(Resume, InterruptedTwiceAndResumedWritesTheUninterruptedMeasurements) {
    const test::SceneCase& c = GetParam();
    const Scene s = read_scene(test::source(c.scene), c.overrides);
    RunOptions whole = options(std::string("resume_whole_") + c.name);
    run_scene(s, whole);

    RunOptions parts = options(std::string("resume_parts_") + c.name);
    run_interrupted(s, parts, 37);
    parts.resume = true;
    run_interrupted(s, parts, 101);
    run_scene(s, parts);
    EXPECT_EQ(measurements(parts.output), measurements(whole.output));
    EXPECT_NE(read_file(parts.output / "run.json").find("\"segments\": 3"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, Resume,
    ::testing::Values(
        // predictor-corrector, Lennard-Jones walls and ghosts
        test::SceneCase{"plain_pc", "tests/scenes/plain_dam_break_2d.toml", {"end_time=0.08"}},
        // Verlet (its saved a^{n+1}), obstacle, pressure and force sensors
        test::SceneCase{"default_verlet", "scenes/dam_break_obstacle_2d.toml", {"particle_spacing=0.008", "end_time=0.1", "output_interval=0.01"}},
        // two-step Verlet (v, rho and dt of the step before, first-order steps every 40 across both
        // interruptions)
        test::SceneCase{"default_two_step", "scenes/dam_break_obstacle_2d.toml",
                   {"particle_spacing=0.008", "end_time=0.1", "output_interval=0.01", "time_stepping.scheme=two_step_verlet"}},
        // Verlet lists (their build positions kept, the rows rebuilt from them), pairs once, a small skin
        // for builds between and across the interruptions; the modern preset's Adami dummies beside them
        test::SceneCase{"default_lists_once", "scenes/dam_break_obstacle_2d.toml",
                   {"particle_spacing=0.008", "end_time=0.1", "output_interval=0.01", "neighbours.search=verlet_lists",
                    "neighbours.skin=0.05", "neighbours.pair_evaluation=once"}},
        test::SceneCase{"modern_lists", "scenes/dam_break_obstacle_2d_modern.toml",
                   {"particle_spacing=0.008", "end_time=0.1", "output_interval=0.01", "neighbours.search=verlet_lists"}},
        // Adami walls (dummies rebuilt from the checkpoint), Fourtakas diffusion, a Shepard filter every 7 steps
        test::SceneCase{"modern_shepard", "scenes/dam_break_obstacle_2d_modern.toml",
                   {"particle_spacing=0.008", "end_time=0.1", "output_interval=0.01", "density_reinitialisation.every=7"}},
        // particle shifting over half rows (its sums from the state a checkpoint restores: nothing of its own kept)
        test::SceneCase{"modern_shifting", "scenes/dam_break_obstacle_2d_modern.toml",
                   {"particle_spacing=0.008", "end_time=0.1", "output_interval=0.01", "neighbours.search=verlet_lists",
                    "neighbours.pair_evaluation=once", "shifting.model=lind_2012"}},
        test::SceneCase{"tall_3d", "scenes/tall_column_3d.toml", {"particle_spacing=0.05", "end_time=0.1", "output_interval=0.01"}}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Resume, ContinuesACompletedShorterRunAndItsParticleSeries) {
    const std::filesystem::path scene = test::source("tests/scenes/plain_dam_break_2d.toml");
    RunOptions whole = options("resume_longer_whole");
    whole.write_particles = true;
    run_scene(read_scene(scene, {"end_time=0.1", "output_interval=0.02"}), whole);

    RunOptions parts = options("resume_longer_parts");
    parts.write_particles = true;
    run_scene(read_scene(scene, {"end_time=0.05", "output_interval=0.02"}), parts);
    parts.resume = true;
    run_scene(read_scene(scene, {"end_time=0.1", "output_interval=0.02"}), parts);
    EXPECT_EQ(measurements(parts.output), measurements(whole.output));
    // The shorter run's final snapshot (t = 0.05 s, not an output time of the longer run) is gone.
    EXPECT_EQ(read_file(parts.output / "particles" / "particles.pvd"), read_file(whole.output / "particles" / "particles.pvd"));
    EXPECT_EQ(test::pvd_files(parts.output / "particles" / "particles.pvd").size(), 6u);
    EXPECT_FALSE(std::filesystem::exists(parts.output / "particles" / "particles_000006.vtp"));
}

std::string refusal(const Scene& s, const RunOptions& o) {
    try {
        run_scene(s, o);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(not refused)";
}

TEST(Resume, RefusesWhatMustNotBeContinued) {
    const std::filesystem::path file = test::source("tests/scenes/plain_dam_break_2d.toml");
    const Scene s = read_scene(file, {"end_time=0.03"});
    RunOptions o = options("resume_refusals");
    EXPECT_NE(refusal(s, [&] { RunOptions r = o; r.resume = true; return r; }()).find("holds no surge run"), std::string::npos);
    run_interrupted(s, o, 20);
    o.resume = true;

    const Scene other = read_scene(file, {"end_time=0.03", "particle_spacing=0.006"});
    const std::string changed = refusal(other, o);
    EXPECT_NE(changed.find("the scene differs"), std::string::npos) << changed;
    EXPECT_NE(changed.find("particle_spacing = 0.006"), std::string::npos) << changed;

    RunOptions rebuilt = o;
    rebuilt.build_id = "another-build";
    EXPECT_NE(refusal(s, rebuilt).find("another build of surge"), std::string::npos);

    RunOptions both = o;
    both.overwrite = true;
    EXPECT_NE(refusal(s, both).find("pass one of them"), std::string::npos);

    run_scene(s, o);  // the one that may continue
    EXPECT_NE(refusal(s, o).find("already reached"), std::string::npos);
}

TEST(Resume, RefusesALaterEndTimeThatMovesTheOutputTimes) {
    // Without the key, output_interval is end_time/50: a later end_time would change the output times.
    const auto dir = test::fresh_output("resume_interval_scene");
    std::filesystem::create_directories(dir);
    std::string text = read_file(test::source("tests/scenes/plain_dam_break_2d.toml"));
    text.erase(text.find("output_interval"), text.find('\n', text.find("output_interval")) - text.find("output_interval"));
    std::ofstream(dir / "no_interval.toml") << text;
    RunOptions o = options("resume_interval");
    run_scene(read_scene(dir / "no_interval.toml", {"end_time=0.03"}), o);
    o.resume = true;
    const std::string m = refusal(read_scene(dir / "no_interval.toml", {"end_time=0.06"}), o);
    EXPECT_NE(m.find("set output_interval explicitly"), std::string::npos) << m;
}

TEST(Resume, RefusesARunThatWentUnstable) {
    const Scene s = read_scene(test::source("tests/scenes/plain_dam_break_2d.toml"),
                               {"equation_of_state.sound_speed=1.0", "output_interval=1.0"});
    RunOptions o = options("resume_unstable");
    EXPECT_THROW(run_scene(s, o), InstabilityError);
    o.resume = true;
    EXPECT_NE(refusal(s, o).find("went unstable"), std::string::npos);
}

}  // namespace
}  // namespace surge
