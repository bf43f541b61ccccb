// SPDX-License-Identifier: BSD-3-Clause
// Pressure read as the wall's load (measure/wall_force_sensor.hpp): along the obstacle's upstream face
// the load integrates to the obstacle's force, behind mirrored ghosts and behind wall dummies; in still
// water the sensors read the hydrostatic load, and a dry one reads zero.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "scene/scene.hpp"
#include "solver/run_scene.hpp"
#include "support/csv.hpp"
#include "support/paths.hpp"

namespace surge {
namespace {

// `scene` with its pressure sensors replaced by `sensors`, written into `dir`.
std::filesystem::path with_sensors(const std::string& scene, const std::string& sensors, const std::filesystem::path& dir) {
    std::ifstream in(test::source(scene));
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    const auto first = s.find("[[measurements.pressure]]");
    const auto after = s.find("[[measurements.force]]");
    EXPECT_TRUE(first != std::string::npos && after != std::string::npos && first < after) << scene;
    s = s.substr(0, first) + sensors + s.substr(after);
    std::filesystem::create_directories(dir);
    const auto file = dir / std::filesystem::path(scene).filename();
    std::ofstream(file) << s;
    return file;
}

std::string sensor(const std::string& name, double x, double y, double nx, double ny) {
    std::ostringstream s;
    s << "[[measurements.pressure]]\nname = \"" << name << "\"\npoint = [" << x << ", " << y << "]\nnormal = [" << nx << ", "
      << ny << "]\nreading = \"wall_force\"\n";
    return s.str();
}

class WallForceLoad : public ::testing::TestWithParam<const char*> {};

// Sensors every 4 mm over the obstacle's 48 mm upstream face, through the impact (to t = 0.2 s, before
// any water reaches the downstream face): the load they read, integrated over the face, is the
// obstacle's force. Not to round-off: each reading is a weighted mean over a footprint of 4h, so the
// integral of the readings is the force smoothed along the face, and the force also has the x pull
// of the water on the obstacle's top. Measured at 8 mm: at worst 3.8 % (ghosts) and 5.6 % (dummies)
// of the largest force apart, 2.1 and 2.4 % over the run; the kernel readings of the same sensors:
// 75 % and 29 % apart at worst, 23 % and 0.5 % over the run.
TEST_P(WallForceLoad, IntegratesToTheObstaclesForce) {
    const std::string scene = GetParam();
    const auto out = test::fresh_output("wall_force_load_" + std::filesystem::path(scene).stem().string());
    std::string sensors;
    constexpr double dy = 0.004;
    constexpr int n = 13;  // y = 0, 4, ..., 48 mm
    for (int k = 0; k < n; ++k) sensors += sensor("S" + std::to_string(k), 0.292, k * dy, -1.0, 0.0);
    const Scene s = read_scene(with_sensors(scene, sensors, out / "scene"), {"particle_spacing=0.008", "end_time=0.2"});
    RunOptions opts;
    opts.output = out / "run";
    opts.write_particles = false;
    run_scene(s, opts);
    const test::Table p = test::read_csv(opts.output / "measurements" / "pressure.csv");
    const test::Table f = test::read_csv(opts.output / "measurements" / "force.csv");
    ASSERT_EQ(p.columns[0].size(), f.columns[0].size());
    const auto& Fx = f.column("Fx [N]");
    const double largest = *std::max_element(Fx.begin(), Fx.end());
    ASSERT_GT(largest, 50.0) << "the surge must have hit the obstacle (N per metre of span)";
    double worst = 0, load = 0, force = 0;
    for (std::size_t r = 0; r < Fx.size(); ++r) {
        double integral = 0;  // trapezoid over the sensors [N/m]
        for (int k = 0; k + 1 < n; ++k)
            integral += 0.5 * dy * (p.column("S" + std::to_string(k) + " [Pa]")[r] + p.column("S" + std::to_string(k + 1) + " [Pa]")[r]);
        worst = std::max(worst, std::abs(integral - Fx[r]));
        load += integral;
        force += Fx[r];
    }
    std::cout << scene << ": largest force " << largest << " N/m, worst |load - force| " << worst << " N/m, load / force over the run "
              << load / force << "\n";
    EXPECT_LT(worst, 0.08 * largest);
    EXPECT_NEAR(load, force, 0.03 * std::abs(force));
}

INSTANTIATE_TEST_SUITE_P(BehindGhostsAndDummies, WallForceLoad,
                         ::testing::Values("scenes/dam_break_obstacle_2d.toml", "scenes/dam_break_obstacle_2d_modern.toml"),
                         [](const auto& info) { return info.index == 0 ? std::string("ghosts") : std::string("dummies"); });

double mean_after(const test::Table& t, const std::string& column, double t0) {
    double sum = 0;
    int n = 0;
    for (std::size_t k = 0; k < t.columns[0].size(); ++k)
        if (t.columns[0][k] >= t0) {
            sum += t.column(column)[k];
            ++n;
        }
    return n ? sum / n : NAN;
}

// Still water 0.2 m deep over a box (tests/scenes/still_water_box_2d.toml), time means over 0.2-0.8 s as
// for the kernel sensors (tests/test_measurements.cpp). Measured: +0.1 % on the wall, +0.3 % on the floor
// and on the box's top (the kernel sensors: -0.6 and -0.8 %).
TEST(WallForceSensor, StillWaterLoadsTheWallsHydrostatically) {
    const auto out = test::fresh_output("wall_force_still_water");
    const std::string sensors = sensor("wall", 0.0, 0.05, 1.0, 0.0) + sensor("floor", 0.1, 0.0, 0.0, 1.0) +
                                sensor("box_top", 0.4, 0.05, 0.0, 1.0) + sensor("dry", 0.8, 0.27, -1.0, 0.0);
    const Scene s = read_scene(with_sensors("tests/scenes/still_water_box_2d.toml", sensors, out / "scene"));
    RunOptions opts;
    opts.output = out / "run";
    opts.write_particles = false;
    run_scene(s, opts);
    const test::Table p = test::read_csv(opts.output / "measurements" / "pressure.csv");
    constexpr double rho0 = 1000, g = 9.81, H = 0.2;
    for (const auto& [name, depth] : {std::pair<std::string, double>{"wall", H - 0.05}, {"floor", H}, {"box_top", H - 0.05}}) {
        SCOPED_TRACE(name);
        EXPECT_NEAR(mean_after(p, name + " [Pa]", 0.2), rho0 * g * depth, 0.01 * rho0 * g * depth);
    }
    for (double v : p.column("dry [Pa]")) EXPECT_EQ(v, 0.0);
}

}  // namespace
}  // namespace surge
