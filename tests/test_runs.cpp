// SPDX-License-Identifier: BSD-3-Clause
// Whole runs: mass is constant, and still water settles to a hydrostatic pressure without any particle
// passing through a wall.
#include <gtest/gtest.h>

#include <cmath>

#include "scene/scene.hpp"
#include "solver/run_scene.hpp"
#include "support/csv.hpp"
#include "support/paths.hpp"
#include "support/vtp.hpp"

namespace surge {
namespace {

TEST(Runs, MassIsConstantAndNoParticleIsLost) {
    const Scene s = read_scene(test::source("tests/scenes/plain_dam_break_2d.toml"),
                               {"end_time=0.15", "output_interval=0.01"});
    RunOptions opts;
    opts.output = test::fresh_output("runs_mass");
    opts.write_particles = false;
    run_scene(s, opts);
    const auto d = test::read_csv(opts.output / "measurements" / "diagnostics.csv");
    const auto& mass = d.column("mass [kg]");
    ASSERT_GE(mass.size(), 15u);
    for (double m : mass) EXPECT_NEAR(m, mass.front(), 1e-12 * mass.front());
    for (double lost : d.column("particles_lost [-]")) EXPECT_EQ(lost, 0.0);
    // The column has collapsed: it is moving, so the run did something.
    EXPECT_GT(d.column("max_speed [m/s]").back(), 1.0);
}

// Still water rings with lightly damped acoustic modes (nu = 1e-6, no artificial viscosity), so the
// pressure is compared with hydrostatics in the time mean over the frames after the first 0.5 s.
TEST(Runs, StillWaterIsHydrostaticAndStaysInTheTank) {
    const Scene s = read_scene(test::source("tests/scenes/still_water_2d.toml"), {"end_time=1.5", "output_interval=0.05"});
    RunOptions opts;
    opts.output = test::fresh_output("runs_hydrostatic");
    run_scene(s, opts);
    const auto files = test::pvd_files(opts.output / "particles" / "particles.pvd");
    ASSERT_EQ(files.size(), 31u);

    const double H = 0.2, rho0 = 1000, g = 9.81, dx = s.particle_spacing, width = s.tank_size[0];
    const int bands = 8;
    std::vector<double> anomaly(bands, 0), count(bands, 0);
    double max_speed = 0;
    for (std::size_t f = 0; f < files.size(); ++f) {
        const auto poly = test::read_vtp(files[f]);
        vtkPointData* pd = poly->GetPointData();
        for (vtkIdType k = 0; k < poly->GetNumberOfPoints(); ++k) {
            if (pd->GetArray("kind")->GetTuple1(k) == 2) continue;
            double x[3];
            poly->GetPoint(k, x);
            // No particle through a wall: the fluid keeps at least a quarter spacing off every wall.
            ASSERT_GT(x[0], 0.25 * dx) << "frame " << f;
            ASSERT_LT(x[0], width - 0.25 * dx) << "frame " << f;
            ASSERT_GT(x[1], 0.25 * dx) << "frame " << f;
            const double* v = pd->GetArray("velocity")->GetTuple3(k);
            max_speed = std::max(max_speed, std::hypot(v[0], v[1]));
            const int b = static_cast<int>(x[1] / (H / bands));
            if (f >= 10 && b >= 0 && b < bands) {
                anomaly[b] += pd->GetArray("pressure")->GetTuple1(k) - rho0 * g * (H - x[1]);
                count[b] += 1;
            }
        }
    }
    // Bands from the floor to three quarters of the depth: near the surface rho0 g (H - z) is small and
    // a relative error meaningless.
    for (int b = 0; b < 6; ++b) {
        ASSERT_GT(count[b], 0);
        const double z = (b + 0.5) * H / bands;
        EXPECT_LT(std::abs(anomaly[b] / count[b]), 0.05 * rho0 * g * (H - z)) << "band at z = " << z << " m";
    }
    RecordProperty("max_speed_m_per_s", std::to_string(max_speed));
    EXPECT_LT(max_speed, 0.05 * std::sqrt(g * H)) << "still water should stay nearly at rest";
}

}  // namespace
}  // namespace surge
