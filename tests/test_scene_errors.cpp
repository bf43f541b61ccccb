// SPDX-License-Identifier: BSD-3-Clause
// Every kind of scene error gives a message naming the file, the line, the key and what was expected.
#include <gtest/gtest.h>

#include <fstream>
#include <algorithm>
#include <cmath>
#include <regex>

#include "core/error.hpp"
#include "scene/scene.hpp"
#include "scene/sensor_face.hpp"
#include "solver/run_scene.hpp"
#include "solver/startup_checks.hpp"
#include "support/paths.hpp"

namespace surge {
namespace {

const char* valid = R"(dimensions = 2
particle_spacing = 0.01
end_time = 0.1
[tank]
size = [1.0, 0.5]
[[fluid]]
min = [0.0, 0.0]
max = [0.2, 0.2]
[[obstacle]]
name = "block"
min = [0.5, 0.0]
max = [0.6, 0.1]
[walls.ghosts]
)";

std::filesystem::path write_scene(const std::string& name, const std::string& text) {
    const auto dir = test::fresh_output("scene_errors_" + name);
    std::filesystem::create_directories(dir);
    const auto file = dir / (name + ".toml");
    std::ofstream(file) << text;
    return file;
}

// The message of the InputError that reading `text` (with overrides) raises.
std::string error_of(const std::string& name, const std::string& text, const std::vector<std::string>& sets = {}) {
    const auto file = write_scene(name, text);
    try {
        read_scene(file, sets);
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no error for scene " << name;
    return "";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
}

TEST(SceneErrors, ValidSceneReads) {
    const Scene s = read_scene(write_scene("valid", valid));
    EXPECT_EQ(s.dimensions, 2);
    EXPECT_EQ(s.obstacles.size(), 1u);
    EXPECT_EQ(s.physics.ghosts, GhostKind::mirrored_velocity);
    EXPECT_FALSE(s.physics.xsph_epsilon.has_value());  // not declared: off
    EXPECT_EQ(s.time_stepping.scheme, TimeScheme::verlet);
    const Scene z = read_scene(write_scene("xsph_zero", std::string(valid) + "[xsph]\nepsilon = 0\n"));
    EXPECT_FALSE(z.physics.xsph_epsilon.has_value());  // epsilon = 0: off as well
    const Scene pc = read_scene(write_scene("valid_pc", valid), {"time_stepping.scheme=predictor_corrector"});
    EXPECT_EQ(pc.time_stepping.scheme, TimeScheme::predictor_corrector);
    const Scene two = read_scene(write_scene("valid_two_step", valid), {"time_stepping.scheme=two_step_verlet"});
    EXPECT_EQ(two.time_stepping.scheme, TimeScheme::two_step_verlet);
    EXPECT_EQ(two.time_stepping.euler_every, 40);
    const Scene every = read_scene(write_scene("valid_two_step_every", valid),
                                   {"time_stepping.scheme=two_step_verlet", "time_stepping.euler_every=25"});
    EXPECT_EQ(every.time_stepping.euler_every, 25);
}

TEST(SceneErrors, EulerStepsBelongToTheTwoStepVerletOnly) {
    const std::string twice = std::string(valid) + "[time_stepping]\nscheme = \"verlet\"\neuler_every = 40\n";
    const std::string m = error_of("euler_verlet", twice);
    EXPECT_TRUE(std::regex_search(m, std::regex("euler_verlet\\.toml:\\d+: key 'time_stepping\\.euler_every'"))) << m;
    EXPECT_NE(m.find("only with scheme = \"two_step_verlet\""), std::string::npos) << m;
    const std::string zero = error_of("euler_zero", std::string(valid) + "[time_stepping]\nscheme = \"two_step_verlet\"\neuler_every = 0\n");
    EXPECT_NE(zero.find("key 'time_stepping.euler_every': expected a number of steps >= 1"), std::string::npos) << zero;
}

TEST(SceneErrors, TheSkinBelongsToVerletListsAndIsAFractionOfTheSupport) {
    const Scene lists = read_scene(write_scene("valid_lists", valid), {"neighbours.search=verlet_lists", "neighbours.skin=0.25"});
    EXPECT_EQ(lists.neighbours.search, NeighbourSearch::verlet_lists);
    EXPECT_EQ(lists.neighbours.skin, 0.25);
    const std::string cells = error_of("skin_cells", std::string(valid) + "[neighbours]\nskin = 0.1\n");
    EXPECT_TRUE(std::regex_search(cells, std::regex("skin_cells\\.toml:\\d+: key 'neighbours\\.skin'"))) << cells;
    EXPECT_NE(cells.find("only with search = \"verlet_lists\""), std::string::npos) << cells;
    for (const char* bad : {"0.0", "-0.1", "1.5"}) {
        const std::string m = error_of("skin_range", std::string(valid) + "[neighbours]\nsearch = \"verlet_lists\"\nskin = " + bad + "\n");
        EXPECT_NE(m.find("key 'neighbours.skin': expected 0 < skin <= 1"), std::string::npos) << bad << ": " << m;
    }
    const std::string word = error_of("search_word", std::string(valid) + "[neighbours]\nsearch = \"octree\"\n");
    EXPECT_NE(word.find("neighbours.search"), std::string::npos) << word;
    EXPECT_NE(word.find("verlet_lists"), std::string::npos) << word;
}

TEST(SceneErrors, ShiftingTakesItsBoundsAndThresholdByDimension) {
    const Scene two = read_scene(write_scene("shift_ok", std::string(valid) + "[shifting]\nmodel = \"lind_2012\"\n"));
    ASSERT_TRUE(two.physics.shifting.has_value());
    EXPECT_EQ(two.physics.shifting->free_surface_threshold, 1.5);
    EXPECT_EQ(two.physics.shifting->coefficient, 2.0);
    EXPECT_EQ(two.physics.shifting->max_shift, 0.1);
    EXPECT_FALSE(read_scene(write_scene("shift_none", valid)).physics.shifting.has_value());
    const std::string m = error_of("shift_threshold", std::string(valid) + "[shifting]\nfree_surface_threshold = 2.0\n");
    EXPECT_TRUE(std::regex_search(m, std::regex("shift_threshold\\.toml:\\d+: key 'shifting\\.free_surface_threshold'"))) << m;
    EXPECT_NE(m.find("expected 0 < threshold < 2"), std::string::npos) << m;
    const std::string bound = error_of("shift_bound", std::string(valid) + "[shifting]\nmax_shift = 0.8\n");
    EXPECT_NE(bound.find("key 'shifting.max_shift': expected 0 < max_shift <= 0.5, a fraction of dx"), std::string::npos) << bound;
    const std::string unknown = error_of("shift_unknown", std::string(valid) + "[shifting]\ncoeficient = 2.0\n");
    EXPECT_NE(unknown.find("unknown key 'shifting.coeficient'"), std::string::npos) << unknown;
}

// A wall_force sensor must sit on a wall face, its normal along an axis into the fluid; the face found
// is the one the measurement reads.
TEST(SceneErrors, WallForceSensorsSitOnAWallFace) {
    auto sensor = [](const std::string& point, const std::string& normal, const std::string& reading = "wall_force") {
        return std::string(valid) + "[[measurements.pressure]]\nname = \"S\"\npoint = " + point + "\nnormal = " + normal +
               "\nreading = \"" + reading + "\"\n";
    };
    struct Case {
        const char* point;
        const char* normal;
        int body, axis;
        double sign, lo, hi;  // the face's extent along its other axis
    };
    for (const Case& c : {Case{"[0.5, 0.05]", "[-1.0, 0.0]", 1, 0, -1.0, 0.0, 0.1}, Case{"[0.6, 0.05]", "[1.0, 0.0]", 1, 0, 1.0, 0.0, 0.1},
                          Case{"[0.55, 0.1]", "[0.0, 1.0]", 1, 1, 1.0, 0.5, 0.6}, Case{"[0.0, 0.1]", "[1.0, 0.0]", 0, 0, 1.0, 0.0, 0.5},
                          Case{"[0.3, 0.0]", "[0.0, 1.0]", 0, 1, 1.0, 0.0, 1.0}, Case{"[1.0, 0.3]", "[-1.0, 0.0]", 0, 0, -1.0, 0.0, 0.5}}) {
        SCOPED_TRACE(std::string(c.point) + " " + c.normal);
        const Scene s = read_scene(write_scene("wall_force_ok", sensor(c.point, c.normal)));
        ASSERT_EQ(s.measurements.pressure.size(), 1u);
        EXPECT_EQ(s.measurements.pressure[0].reading, PressureReading::wall_force);
        const std::optional<SensorFace> face = sensor_face(s, s.measurements.pressure[0]);
        ASSERT_TRUE(face.has_value());
        EXPECT_EQ(face->body, c.body);
        EXPECT_EQ(face->axis, c.axis);
        EXPECT_EQ(face->sign, c.sign);
        EXPECT_EQ(face->lo[1 - c.axis], c.lo);
        EXPECT_EQ(face->hi[1 - c.axis], c.hi);
    }
    EXPECT_EQ(read_scene(write_scene("kernel_reading", sensor("[0.0, 0.1]", "[1.0, 0.0]", "kernel"))).measurements.pressure[0].reading,
              PressureReading::kernel);
    for (const auto& [name, text] : std::vector<std::pair<std::string, std::string>>{
             {"off_face", sensor("[0.45, 0.05]", "[-1.0, 0.0]")},  // in the water, on no face
             {"inward", sensor("[0.5, 0.05]", "[1.0, 0.0]")},      // the normal into the block
             {"diagonal", sensor("[0.5, 0.05]", "[-0.6, 0.8]")},   // not along an axis
             {"open_top", sensor("[0.3, 0.5]", "[0.0, -1.0]")},    // the open top is no wall
             {"flush", sensor("[0.55, 0.0]", "[0.0, -1.0]")}}) {   // the block's foot, on the floor
        const std::string m = error_of("wall_force_" + name, text);
        EXPECT_NE(m.find("pressure sensor 'S' (reading = \"wall_force\")"), std::string::npos) << name << ": " << m;
        EXPECT_NE(m.find("expected a point on a wall face"), std::string::npos) << name << ": " << m;
    }
    const std::string word = error_of("reading_word", sensor("[0.5, 0.05]", "[-1.0, 0.0]", "force"));
    EXPECT_NE(word.find("expected one of \"kernel\", \"wall_force\", got \"force\""), std::string::npos) << word;
}

TEST(SceneErrors, UnknownKeyNamesFileLineKeyAndTheKnownKeys) {
    const std::string m = error_of("unknown", "particle_spaceing = 0.01\n" + std::string(valid));
    EXPECT_TRUE(std::regex_search(m, std::regex("unknown\\.toml:1: unknown key 'particle_spaceing'"))) << m;
    EXPECT_NE(m.find("particle_spacing"), std::string::npos) << m;
}

TEST(SceneErrors, UnknownNestedKey) {
    const std::string m = error_of("nested", replace(valid, "[walls.ghosts]\n", "[walls.ghosts]\nvelocty = \"mirrored\"\n"));
    EXPECT_NE(m.find("nested.toml:14: unknown key 'walls.ghosts.velocty'"), std::string::npos) << m;
}

TEST(SceneErrors, WrongTypeSaysWhatWasExpected) {
    const std::string m = error_of("type", replace(valid, "particle_spacing = 0.01", "particle_spacing = \"fine\""));
    EXPECT_NE(m.find("type.toml:2: key 'particle_spacing': expected a number [m], got text"), std::string::npos) << m;
}

TEST(SceneErrors, MissingRequiredKey) {
    const std::string m = error_of("missing", replace(valid, "end_time = 0.1\n", ""));
    EXPECT_NE(m.find("key 'end_time': missing; expected a number [s]"), std::string::npos) << m;
}

TEST(SceneErrors, WordNotInTheList) {
    const std::string m = error_of("word", std::string(valid) + "[kernel]\ntype = \"gaussian\"\n");
    EXPECT_NE(m.find("key 'kernel.type': expected one of \"cubic_spline\", \"wendland_c2\", got \"gaussian\""),
              std::string::npos) << m;
}

TEST(SceneErrors, ArrayOfTheWrongLength) {
    const std::string m = error_of("length", replace(valid, "size = [1.0, 0.5]", "size = [1.0, 0.5, 0.3]"));
    EXPECT_NE(m.find("key 'tank.size': expected an array of 2 numbers [m]"), std::string::npos) << m;
}

TEST(SceneErrors, SyntaxErrorNamesTheLine) {
    const std::string m = error_of("syntax", replace(valid, "end_time = 0.1", "end_time = = 0.1"));
    EXPECT_NE(m.find("syntax.toml:3:"), std::string::npos) << m;
}

TEST(SceneErrors, FluidOutsideTheTank) {
    const std::string m = error_of("outside", replace(valid, "max = [0.2, 0.2]", "max = [0.2, 0.7]"));
    EXPECT_NE(m.find("reaches outside the tank"), std::string::npos) << m;
    EXPECT_NE(m.find("key 'fluid'"), std::string::npos) << m;
}

TEST(SceneErrors, FluidOverlappingAnObstacle) {
    const std::string m = error_of("overlap", replace(valid, "max = [0.2, 0.2]", "max = [0.55, 0.2]"));
    EXPECT_NE(m.find("overlaps obstacle 'block'"), std::string::npos) << m;
}

TEST(SceneErrors, SpacingTooCoarseForAnObstacle) {
    const std::string m = error_of("coarse", valid, {"particle_spacing=0.12"});
    EXPECT_NE(m.find("obstacle 'block'"), std::string::npos) << m;
    EXPECT_NE(m.find("narrower than one particle spacing"), std::string::npos) << m;
    // Narrower than the support 2h but wider than a spacing: read (a start-up warning says so).
    EXPECT_NO_THROW(read_scene(write_scene("coarse_ok", valid), {"particle_spacing=0.05"}));
}

TEST(SceneErrors, AdamiWallsReplaceTheOtherWallModels) {
    const std::string m = error_of("adami_and_ghosts", std::string(valid) + "[walls.adami_2012]\n");
    EXPECT_NE(m.find("walls.adami_2012"), std::string::npos) << m;
    EXPECT_NE(m.find("replaces the mirrored ghosts"), std::string::npos) << m;
}

TEST(SceneErrors, NoWallModel) {
    const std::string m = error_of("nowalls", replace(valid, "[walls.ghosts]\n", ""));
    EXPECT_NE(m.find("no wall model"), std::string::npos) << m;
}

TEST(SceneErrors, OutOfRangeValue) {
    const std::string m = error_of("range", std::string(valid) + "[xsph]\nepsilon = 2.0\n");
    EXPECT_NE(m.find("key 'xsph.epsilon': expected 0 <= epsilon <= 1"), std::string::npos) << m;
}

TEST(SceneErrors, CommandLineOverrides) {
    EXPECT_NE(error_of("set1", valid, {"particle_spacing"}).find("expected key=value"), std::string::npos);
    EXPECT_NE(error_of("set2", valid, {"tank.size.x=1"}).find("'size' is not a table"), std::string::npos);
    // An array of tables is reached by index; a bad index says which exist.
    EXPECT_NE(error_of("set2b", valid, {"fluid.3.fill=exact"}).find("'fluid' is a list of 1 tables; expected fluid.N.key with N from 0 to 1 - 1"),
              std::string::npos);
    EXPECT_NE(error_of("set2c", valid, {"fluid.0.fill=exactly"}).find("key 'fluid[0].fill': expected one of"), std::string::npos);
    const std::string m = error_of("set3", valid, {"end_time=soon"});
    EXPECT_NE(m.find("command line --set: key 'end_time': expected a number [s], got text"), std::string::npos) << m;
    const Scene s = read_scene(write_scene("set4", valid), {"particle_spacing=0.005", "kernel.type=wendland_c2"});
    EXPECT_EQ(s.particle_spacing, 0.005);
    EXPECT_EQ(s.physics.kernel, KernelKind::wendland_c2);
}

TEST(SceneErrors, NonEmptyOutputFolderIsRefusedUnlessOverwrite) {
    const Scene s = read_scene(write_scene("folder", valid), {"end_time=0.001"});
    const auto out = test::fresh_output("scene_errors_folder_run");
    std::filesystem::create_directories(out);
    std::ofstream(out / "run.json") << "{}";
    std::ofstream(out / "notes.txt") << "mine";
    RunOptions opts;
    opts.output = out;
    opts.write_particles = false;
    try {
        run_scene(s, opts);
        ADD_FAILURE() << "a non-empty folder was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("--overwrite"), std::string::npos) << e.what();
    }
    opts.overwrite = true;
    run_scene(s, opts);
    EXPECT_TRUE(std::filesystem::exists(out / "notes.txt"));  // not ours: left alone
    EXPECT_GT(std::filesystem::file_size(out / "run.json"), 10u);
}

TEST(StartupWarnings, NameEachParameterOutsideItsSafeRange) {
    const Scene ok = read_scene(write_scene("warn_ok", valid));
    const double H = 0.2, c0 = std::sqrt(200 * 9.81 * H);
    EXPECT_TRUE(startup_warnings(ok, {1.3 * 0.01, c0, H}).empty());

    const Scene bad = read_scene(write_scene("warn_bad", valid), {"kernel.smoothing_length_ratio=2.5", "particle_spacing=0.02"});
    const auto w = startup_warnings(bad, {2.5 * 0.02, 0.5 * c0, H});
    auto has = [&](const std::string& text) {
        return std::any_of(w.begin(), w.end(), [&](const std::string& m) { return m.find(text) != std::string::npos; });
    };
    EXPECT_TRUE(has("Mach number")) << ::testing::PrintToString(w);
    EXPECT_TRUE(has("h/dx = 2.5")) << ::testing::PrintToString(w);
    EXPECT_FALSE(has("obstacle 'block' is")) << "0.1 m / 0.02 m = 5 spacings across";
    EXPECT_FALSE(has("two_step_verlet"));

    auto two_step_warned = [&](const std::vector<std::string>& sets) {
        const auto v = startup_warnings(read_scene(write_scene("warn_two_step", valid), sets), {1.3 * 0.01, c0, H});
        return std::any_of(v.begin(), v.end(), [](const std::string& m) { return m.find("\"two_step_verlet\" with neither") != std::string::npos; });
    };
    EXPECT_TRUE(two_step_warned({"time_stepping.scheme=two_step_verlet"}));
    EXPECT_FALSE(two_step_warned({"time_stepping.scheme=two_step_verlet", "artificial_viscosity.alpha=0.01"}));
    EXPECT_FALSE(two_step_warned({"time_stepping.scheme=two_step_verlet", "density_diffusion.delta=0.1"}));
    EXPECT_TRUE(two_step_warned({"time_stepping.scheme=two_step_verlet", "artificial_viscosity.alpha=0"}));
}

}  // namespace
}  // namespace surge
