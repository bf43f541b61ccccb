// SPDX-License-Identifier: BSD-3-Clause
// A plain dam break (column a x 2a) follows Martin & Moyce 1952's surge front, Z = x_front / a against
// T = t sqrt(2 g / a), within 5% for 1 <= T <= 3 after one fitted time shift |dT| <= 0.5, reported.
// The experiment's gate release delays its front; interFoam on the damBreak geometry leads by dT ~ 0.3.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "scene/scene.hpp"
#include "solver/run_scene.hpp"
#include "support/csv.hpp"
#include "support/paths.hpp"

namespace surge {
namespace {

struct Point2 {
    double T, Z;
};

// Martin & Moyce Table 2 (n^2 = 2, a = 2.25 in), Ocellaris transcription: columns Z, T.
std::vector<Point2> martin_moyce() {
    std::ifstream in(test::source("validation/lab_data/martin-moyce-1952/mm1952_table2_surge_front_n2eq2_a2.25in.csv"));
    std::vector<Point2> out;
    std::string line;
    bool header_seen = false;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        if (!header_seen) {
            header_seen = true;
            continue;
        }
        std::stringstream s(line);
        std::string z, t;
        std::getline(s, z, ',');
        std::getline(s, t, ',');
        out.push_back({std::stod(t), std::stod(z)});
    }
    return out;
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
    if (at <= x.front()) return y.front();
    for (std::size_t k = 1; k < x.size(); ++k)
        if (at <= x[k]) return y[k - 1] + (y[k] - y[k - 1]) * (at - x[k - 1]) / (x[k] - x[k - 1]);
    return y.back();
}

TEST(DamBreak, FrontFollowsMartinMoyceAfterOneTimeShift) {
    const Scene s = read_scene(test::source("tests/scenes/plain_dam_break_2d.toml"));
    RunOptions opts;
    opts.output = test::fresh_output("dam_break_front");
    opts.write_particles = false;
    run_scene(s, opts);
    const auto front = test::read_csv(opts.output / "measurements" / "surge_front.csv");
    const double a = s.fluid.front().hi[0], g = s.gravity;
    std::vector<double> T, Z;
    for (std::size_t k = 0; k < front.columns[0].size(); ++k) {
        T.push_back(front.columns[0][k] * std::sqrt(2 * g / a));
        Z.push_back(front.columns[1][k] / a);
    }
    ASSERT_GT(T.back(), 3.3);
    EXPECT_NEAR(Z.front(), 1.0, s.particle_spacing / a);  // at t = 0 the front is the column's face

    std::vector<Point2> lab;
    for (const Point2& p : martin_moyce())
        if (p.T >= 1.0 && p.T <= 3.0) lab.push_back(p);
    ASSERT_GE(lab.size(), 8u);

    // The experiment lags: compare Z_lab(T) with Z_sph(T - dT).
    double best_shift = 0, best_error = 1e9;
    for (double shift = -0.5; shift <= 0.5 + 1e-12; shift += 0.005) {
        double worst = 0;
        for (const Point2& p : lab) worst = std::max(worst, std::abs(interpolate(T, Z, p.T - shift) - p.Z) / p.Z);
        if (worst < best_error) {
            best_error = worst;
            best_shift = shift;
        }
    }
    std::printf("Martin & Moyce: fitted shift dT = %.3f, max relative front error for 1 <= T <= 3: %.2f%%\n",
                best_shift, 100 * best_error);
    RecordProperty("fitted_shift_T", std::to_string(best_shift));
    RecordProperty("max_relative_error", std::to_string(best_error));
    EXPECT_LT(best_error, 0.05);
    EXPECT_LT(std::abs(best_shift), 0.5 - 1e-9) << "the best shift sits at the edge of the allowed range";
}

}  // namespace
}  // namespace surge
