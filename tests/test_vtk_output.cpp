// SPDX-License-Identifier: BSD-3-Clause
// Particle output opens with VTK's XML reader: a .pvd series of .vtp files with position, velocity,
// density, pressure, kind and id for every fluid and wall particle.
#include <gtest/gtest.h>

#include <set>

#include "scene/scene.hpp"
#include "solver/run_scene.hpp"
#include "support/paths.hpp"
#include "support/vtp.hpp"

namespace surge {
namespace {

TEST(VtkOutput, SeriesOpensWithVtkAndHasEveryField) {
    const Scene s = read_scene(test::source("tests/scenes/still_water_2d.toml"),
                               {"end_time=0.01", "output_interval=0.005"});
    RunOptions opts;
    opts.output = test::fresh_output("vtk_output");
    const RunSummary r = run_scene(s, opts);

    const auto files = test::pvd_files(opts.output / "particles" / "particles.pvd");
    ASSERT_EQ(files.size(), 3u);  // t = 0, 0.005, 0.01
    const auto poly = test::read_vtp(files.back());
    ASSERT_NE(poly, nullptr);
    const vtkIdType n = poly->GetNumberOfPoints();
    EXPECT_GT(n, r.particles);  // fluid and wall particles
    EXPECT_EQ(poly->GetNumberOfVerts(), n);
    vtkPointData* pd = poly->GetPointData();
    for (const char* name : {"velocity", "density", "pressure", "kind", "id"})
        ASSERT_NE(pd->GetArray(name), nullptr) << name;
    EXPECT_EQ(pd->GetArray("velocity")->GetNumberOfComponents(), 3);
    std::set<long long> ids;
    long fluid = 0, wall = 0;
    for (vtkIdType k = 0; k < n; ++k) {
        ids.insert(static_cast<long long>(pd->GetArray("id")->GetTuple1(k)));
        const int kind = static_cast<int>(pd->GetArray("kind")->GetTuple1(k));
        EXPECT_TRUE(kind >= 0 && kind <= 2);
        (kind == 2 ? wall : fluid)++;
        if (kind == 0) {
            EXPECT_GT(pd->GetArray("density")->GetTuple1(k), 950.0);
        }
    }
    EXPECT_EQ(static_cast<vtkIdType>(ids.size()), n);
    EXPECT_EQ(fluid, r.particles);
    EXPECT_GT(wall, 0);
}

}  // namespace
}  // namespace surge
