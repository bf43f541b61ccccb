// SPDX-License-Identifier: BSD-3-Clause
// A run that goes unphysical stops with a diagnosis (step, time, particle ids, likely cause) and
// leaves its last state, instead of writing garbage.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/error.hpp"
#include "interactions/xsph.hpp"
#include "kernels/cubic_spline.hpp"
#include "solver/instability_report.hpp"
#include "scene/scene.hpp"
#include "solver/run_scene.hpp"
#include "support/paths.hpp"
#include "support/vtp.hpp"

namespace surge {
namespace {

// Runs the plain dam break with `sets` into `output`, which must stop unstable: its message, after
// checking that run.json says so ("" when the run went on).
std::string stop_message(const std::filesystem::path& output, const std::vector<std::string>& sets) {
    const Scene s = read_scene(test::source("tests/scenes/plain_dam_break_2d.toml"), sets);
    RunOptions opts;
    opts.output = output;
    std::string m;
    try {
        run_scene(s, opts);
        ADD_FAILURE() << "the run went on";
    } catch (const InstabilityError& e) {
        m = e.what();
    }
    std::ifstream in(opts.output / "run.json");
    const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(json.find("\"status\": \"unstable\""), std::string::npos) << json;
    return m;
}

TEST(GuardRails, TooLowASoundSpeedStopsOnTheSpeedOfSound) {
    // c0 = 1 m/s against a 2 m/s surge: the flow outruns its sound speed (Mach 2 at the front).
    const auto output = test::fresh_output("guard_speed");
    const std::string m = stop_message(output, {"equation_of_state.sound_speed=1.0", "output_interval=1.0"});
    EXPECT_NE(m.find("run stopped at step "), std::string::npos) << m;
    EXPECT_NE(m.find("move faster than the sound speed c0 = 1 m/s"), std::string::npos) << m;
    EXPECT_NE(m.find("particle id "), std::string::npos) << m;
    EXPECT_NE(m.find("likely cause: a flow faster than its sound speed"), std::string::npos) << m;
    EXPECT_NE(m.find("fluid neighbours within 2h"), std::string::npos) << m;
    EXPECT_NE(m.find("XSPH weight"), std::string::npos) << m;
    EXPECT_EQ(m.find("density outside"), std::string::npos) << m;  // it stopped on the first to go
    // The state at t = 0 and the last state, nothing after it.
    EXPECT_EQ(test::pvd_files(output / "particles" / "particles.pvd").size(), 2u);
}

TEST(GuardRails, AColumnTooDeepForItsSoundSpeedStopsOnTheDensityBand) {
    // c0 = 0.5 m/s under 0.2 m of water: the hydrostatic Tait density at the floor,
    // (1 + 7 g H / c0^2)^(1/7) rho0 = 1.78 rho0, is far outside weak compressibility while nothing moves yet.
    const std::string m = stop_message(test::fresh_output("guard_density"), {"equation_of_state.sound_speed=0.5", "output_interval=1.0"});
    EXPECT_NE(m.find("run stopped at step 1,"), std::string::npos) << m;
    EXPECT_NE(m.find("density outside 0.5-1.5 rho0"), std::string::npos) << m;
    EXPECT_NE(m.find("particle id "), std::string::npos) << m;
    EXPECT_NE(m.find("likely cause: compression beyond weak compressibility"), std::string::npos) << m;
}

// The stopped run's clue to a clump: the XSPH weight epsilon sum_j (m_j / rho_bar_ij) W_ij is about 0.37
// inside a regular lattice, and above 1 around the particle the modern preset's 1 mm run lost (its
// neighbours' distances at t = 0.86653 s, from a trace of that run, on one side of it).
TEST(GuardRails, TheXsphWeightNamesAClump) {
    const double dx = 1e-3, h = 1.3 * dx, rho0 = 1000.0, m = rho0 * dx * dx;
    const struct {
        CubicSpline<2> kernel;
        XsphMonaghan1989 xsph;
    } phys{CubicSpline<2>(h), XsphMonaghan1989{0.5, true}};
    auto weight = [](const std::string& s) {
        const auto at = s.find("XSPH weight ");
        return at == std::string::npos ? -1.0 : std::stod(s.substr(at + 12));
    };
    FluidParticles<2> lattice;
    for (int a = -5; a <= 5; ++a)
        for (int b = -5; b <= 5; ++b) lattice.push_back(Vec<2>(a * dx, b * dx), rho0, m);
    const std::string regular = fluid_neighbourhood(phys, lattice, 60);  // the centre
    EXPECT_NEAR(weight(regular), 0.37, 0.01) << regular;
    EXPECT_EQ(regular.find("above 1"), std::string::npos) << regular;
    EXPECT_NE(regular.find("20 fluid neighbours within 2h, the nearest at 0.769 h"), std::string::npos) << regular;

    FluidParticles<2> clump;
    clump.push_back(Vec<2>::Zero(), rho0, m);
    const double r_mm[] = {0.3356, 0.4545, 0.4861, 0.6418, 0.7476, 0.7762, 0.7774, 0.8392, 0.8402,
                           0.8517, 0.8662, 0.8760, 1.263, 1.304, 1.336};
    for (int k = 0; k < 15; ++k) {
        const double angle = 0.1 + 0.2 * k;  // over a half plane
        clump.push_back(1e-3 * r_mm[k] * Vec<2>(std::cos(angle), std::sin(angle)), rho0, m);
    }
    const std::string clumped = fluid_neighbourhood(phys, clump, 0);
    EXPECT_GT(weight(clumped), 1.0) << clumped;
    EXPECT_NE(clumped.find("above 1: its XSPH drift runs against its own velocity"), std::string::npos) << clumped;
}

TEST(GuardRails, StartsQuietOnTheShippedScenes) {
    for (const char* scene : {"scenes/dam_break_obstacle_2d.toml", "scenes/wall_impact_2d.toml", "scenes/tall_column_3d.toml"}) {
        const Scene s = read_scene(test::source(scene), {"end_time=1e-4"});
        RunOptions opts;
        opts.output = test::fresh_output(std::string("guard_quiet_") + s.name);
        opts.write_particles = false;
        std::ostringstream log;
        opts.log = &log;
        EXPECT_NO_THROW(run_scene(s, opts)) << scene;
        EXPECT_EQ(log.str().find("warning"), std::string::npos) << log.str();
    }
}

}  // namespace
}  // namespace surge
