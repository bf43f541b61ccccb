// SPDX-License-Identifier: BSD-3-Clause
// [neighbours] search = "verlet_lists" (solver/verlet_lists.hpp; the rows themselves: test_neighbour_list.cpp):
// pairs once splits the rows by listed pairs; the lists stand until a particle has moved skin / 2; whole runs agree with the cell search to round-off, with builds along the way, and
// differ from it (the mode really switches); the same thread count repeats a run exactly.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <regex>

#include "boundaries/dummy_particles.hpp"
#include "boundaries/mirror_ghosts.hpp"
#include "boundaries/solid_distance.hpp"
#include "interactions/lennard_jones_wall.hpp"
#include "neighbours/cell_list.hpp"
#include "neighbours/neighbour_list.hpp"
#include "scene/scene.hpp"
#include "solver/fluid_rates.hpp"
#include "solver/pairwise_rates.hpp"
#include "solver/run_scene.hpp"
#include "solver/verlet_lists.hpp"
#include "support/csv.hpp"
#include "support/paths.hpp"
#include "support/run_difference.hpp"
#include "support/run_files.hpp"
#include "support/sorted_cloud.hpp"
#include "support/vtp.hpp"

namespace surge {
namespace {

using test::sorted_cloud;

// Pairs once over the lists splits the particles into one range per thread by listed pairs: each range
// holds its share of the entries to within one row, the ranges tile [0, n), and a thread count above the
// rows' number leaves ranges empty rather than overlapping.
TEST(VerletLists, ThreadsTakeEqualSharesOfTheListedPairs) {
    std::mt19937 rng(3);
    std::uniform_int_distribution<Index> length(0, 40);
    std::vector<Index> row_start{0};
    Index longest = 0;
    for (int i = 0; i < 5000; ++i) {
        const Index l = i < 2500 ? length(rng) : length(rng) / 8;  // long rows first, short ones after: equal counts would be unequal work
        longest = std::max(longest, l);
        row_start.push_back(row_start.back() + l);
    }
    const Index n = static_cast<Index>(row_start.size()) - 1;
    const long long total = row_start[n];
    for (int threads : {1, 2, 3, 8, 6000}) {
        Index previous = 0;
        for (int t = 0; t <= threads; ++t) {
            const Index first = t == threads ? n : equal_pairs_start(row_start.data(), n, t, threads);
            EXPECT_GE(first, previous) << threads << " threads, range " << t;
            if (t == 0) {
                EXPECT_EQ(first, 0);
            } else {
                const long long entries = row_start[first] - row_start[previous];
                EXPECT_LE(std::llabs(entries - total / threads), longest + 1) << threads << " threads, range " << t - 1;
            }
            previous = first;
        }
    }
    // the equal-count split of these rows would give the first thread almost all the pairs
    EXPECT_GT(row_start[n / 2], 0.8 * static_cast<double>(total));
}

TEST(VerletLists, StandUntilAParticleHasMovedHalfTheSkin) {
    const Real support = 0.1, skin = 0.02;
    VerletLists<2> lists(support, skin, false);
    EXPECT_DOUBLE_EQ(lists.list_radius(), 0.12);
    CellList<2> cells;
    auto x = sorted_cloud<2>(200, 5, lists.list_radius(), cells);
    EXPECT_FALSE(lists.hold_for(x)) << "before any build";
    lists.build(x, cells.ranges(), {});
    EXPECT_TRUE(lists.hold_for(x));
    auto moved = x;
    moved[17][0] += 0.499 * skin;
    EXPECT_TRUE(lists.hold_for(moved));
    moved[17][0] = x[17][0] + 0.501 * skin;
    EXPECT_FALSE(lists.hold_for(moved));
    moved = x;
    moved[3] += Vec<2>(0.3, 0.4) * skin;  // |d| = skin / 2 exactly
    EXPECT_FALSE(lists.hold_for(moved));
    moved.pop_back();
    EXPECT_FALSE(lists.hold_for(moved)) << "a particle removed";
    lists.invalidate();
    EXPECT_FALSE(lists.hold_for(x));
    EXPECT_EQ(lists.builds(), 1);
}

// A tank open at the top with an obstacle on its floor and one in the water.
template <int Dim>
std::vector<SolidBody<Dim>> tank_with_obstacles() {
    std::vector<SolidBody<Dim>> bodies(3);
    bodies[0].name = "tank";
    bodies[0].box = {Vec<Dim>::Zero(), Vec<Dim>::Constant(0.4)};
    bodies[0].fluid_inside = true;
    bodies[0].closed_faces.assign(2 * Dim, true);
    bodies[0].closed_faces[2 * (Dim - 1) + 1] = false;
    bodies[1].name = "floor_block";
    bodies[1].box = {Vec<Dim>::Constant(0.1), Vec<Dim>::Constant(0.2)};
    bodies[1].box.lo[Dim - 1] = 0.0;
    bodies[2].name = "thin_plate";
    bodies[2].box = {Vec<Dim>::Constant(0.25), Vec<Dim>::Constant(0.3)};
    bodies[2].box.hi[0] = 0.265;  // thinner than the support
    for (std::size_t b = 1; b < bodies.size(); ++b) {
        bodies[b].fluid_inside = false;
        bodies[b].closed_faces.assign(2 * Dim, true);
    }
    return bodies;
}

// n fluid particles scattered in the box [lo, hi]^Dim, none inside an obstacle.
template <int Dim>
FluidParticles<Dim> scattered_fluid(const std::vector<SolidBody<Dim>>& bodies, Index n, unsigned seed, Real lo, Real hi) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<Real> u(lo, hi);
    FluidParticles<Dim> fluid;
    while (fluid.size() < n) {
        Vec<Dim> p;
        for (int a = 0; a < Dim; ++a) p[a] = u(rng);
        if (bodies[1].box.contains(p) || bodies[2].box.contains(p)) continue;
        fluid.push_back(p, 1000.0, 0.1);
        fluid.v.back() = p;
    }
    return fluid;
}

// Each position moved by a random distance below `most` in a random direction.
template <int Dim>
void move_each_by_less_than(std::vector<Vec<Dim>>& x, Real most, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<Real> n01;
    std::uniform_real_distribution<Real> u(0.0, most);
    for (auto& p : x) {
        Vec<Dim> d;
        for (int a = 0; a < Dim; ++a) d[a] = n01(rng);
        p += u(rng) / d.norm() * d;
    }
}

// distance_to_solid(x) bounds the distance from x to every ghost, Adami dummy and Type I wall particle
// (what lets Verlet lists skip a particle's wall searches).
template <int Dim>
void expect_no_wall_source_nearer_than_the_bound() {
    const Real dx = 0.01, support = 0.026;
    const std::vector<SolidBody<Dim>> bodies = tank_with_obstacles<Dim>();
    const FluidParticles<Dim> fluid = scattered_fluid(bodies, 4000, 13, -0.05, 0.55);  // the tank and the splash room
    Ghosts<Dim> ghosts;
    GhostMaker<Dim>{mirror_planes(bodies), support, GhostVelocity::mirrored}.make(fluid, ghosts);
    std::vector<Vec<Dim>> sources = ghosts.x;
    for (const auto& w : make_wall_particles(bodies, dx).x) sources.push_back(w);
    for (const auto& w : make_dummy_particles(bodies, dx, support).x) sources.push_back(w);
    ASSERT_GT(ghosts.size(), 500);
    long near = 0;
    for (Index i = 0; i < fluid.size(); ++i) {
        const Real bound = distance_to_solid(bodies, fluid.x[i]);
        Real nearest = INFINITY;
        for (const auto& s : sources) nearest = std::min(nearest, (fluid.x[i] - s).norm());
        ASSERT_GE(nearest, bound - 1e-12) << "fluid particle " << i << " at " << fluid.x[i].transpose();
        near += bound < support;
    }
    EXPECT_GT(near, 100);
}

TEST(VerletLists, NoWallSourceLiesNearerThanTheDistanceToTheSolid2D) { expect_no_wall_source_nearer_than_the_bound<2>(); }
TEST(VerletLists, NoWallSourceLiesNearerThanTheDistanceToTheSolid3D) { expect_no_wall_source_nearer_than_the_bound<3>(); }

// While the lists hold, the ghosts mirrored from the particles near the walls at the build are all the
// ghosts, in the same order (what the listed rate passes rely on): the fluid built, then each particle
// moved by up to 0.499 skin in a random direction.
template <int Dim>
void expect_ghosts_of_the_near_wall_particles_are_all_the_ghosts() {
    const Real support = 0.026, skin = 0.3 * support;
    const std::vector<SolidBody<Dim>> bodies = tank_with_obstacles<Dim>();
    FluidParticles<Dim> fluid = scattered_fluid(bodies, 4000, 17, 0.0, 0.4);  // the tank
    VerletLists<Dim> lists(support, skin, true);
    CellList<Dim> cells;
    cells.build(CellGrid<Dim>::covering(Vec<Dim>::Constant(-0.1), Vec<Dim>::Constant(0.6), lists.list_radius()), fluid.x);
    fluid.permute(cells.order());
    cells.adopt_sorted();
    lists.build(fluid.x, cells.ranges(), bodies);
    move_each_by_less_than(fluid.x, 0.499 * skin, 5);
    ASSERT_TRUE(lists.hold_for(fluid.x));

    GhostMaker<Dim> maker{mirror_planes(bodies), support, GhostVelocity::mirrored};
    ASSERT_LT(maker.reach, lists.wall_clearance());
    Ghosts<Dim> all, from_near;
    std::vector<Ghosts<Dim>> parts;
    maker.make(fluid, all);
    maker.make_from(fluid, lists.near_wall_particles(), from_near, parts);
    ASSERT_GT(all.size(), 300);
    EXPECT_GT(fluid.size() - static_cast<Index>(lists.near_wall_particles().size()), fluid.size() / 4)
        << "too few particles away from the walls to test anything";
    EXPECT_EQ(from_near.x, all.x);
    EXPECT_EQ(from_near.v, all.v);
    EXPECT_EQ(from_near.source, all.source);
    EXPECT_EQ(from_near.body, all.body);
    EXPECT_EQ(from_near.flipped, all.flipped);

    // A reach beyond the clearance finds ghosts of particles that were not near the walls: the
    // comparison sees a missing candidate.
    maker.reach = lists.wall_clearance() + 0.5 * skin;
    maker.make(fluid, all);
    maker.make_from(fluid, lists.near_wall_particles(), from_near, parts);
    EXPECT_LT(from_near.size(), all.size());
}

// The Type I wall force over the lists' wall rows is the wall-cell search's to the bit while the lists
// hold: the same wall particles within the force's reach, in the same order (the fluid built, then
// moved by up to 0.499 skin). Wall rows of half the reach miss some: the comparison sees it.
template <int Dim>
struct WallForceOnly {
    static constexpr int dim = Dim;
    LennardJonesWall wall_force;
    Vec<Dim> gravity;
};

template <int Dim>
void expect_wall_rows_give_the_wall_searches_force() {
    const Real dx = 0.01, support = 2.6 * dx, skin = 0.3 * support;
    const std::vector<SolidBody<Dim>> bodies = tank_with_obstacles<Dim>();
    FluidParticles<Dim> fluid = scattered_fluid(bodies, 4000, 23, 0.0, 0.4);
    VerletLists<Dim> lists(support, skin, true);
    const auto grid = CellGrid<Dim>::covering(Vec<Dim>::Constant(-0.1), Vec<Dim>::Constant(0.6), lists.list_radius());
    CellList<Dim> cells, wall_cells;
    cells.build(grid, fluid.x);
    fluid.permute(cells.order());
    cells.adopt_sorted();
    std::vector<Vec<Dim>> walls;
    {
        const auto unsorted = make_wall_particles(bodies, dx).x;
        wall_cells.build(grid, unsorted);
        for (Index k : wall_cells.order()) walls.push_back(unsorted[k]);
        wall_cells.build(grid, walls);
    }
    const WallForceOnly<Dim> phys{LennardJonesWall{1.0, dx}, Vec<Dim>::Zero()};
    const auto force = [&](const VerletLists<Dim>& l, bool rows, Index i) {
        ListedNeighbourhood<Dim> nb{};
        nb.wall_x = walls.data();
        nb.wall_cells = wall_cells.ranges();
        if (rows) {
            nb.wall_row_start = l.wall_list()->row_start();
            nb.wall_neighbours = l.wall_list()->neighbours();
        }
        FluidRates<Dim> acc;
        add_walls_and_gravity(phys, particle_ref(fluid, i), nb, acc, true, i);
        return acc;
    };
    lists.build(fluid.x, cells.ranges(), bodies, ListedWalls<Dim>{walls.data(), wall_cells.ranges(), dx});
    ASSERT_NE(lists.wall_list(), nullptr);
    move_each_by_less_than(fluid.x, 0.499 * skin, 3);
    ASSERT_TRUE(lists.hold_for(fluid.x));
    long pushed = 0;
    for (Index i = 0; i < fluid.size(); ++i) {
        const FluidRates<Dim> searched = force(lists, false, i), listed = force(lists, true, i);
        for (int a = 0; a < Dim; ++a) ASSERT_EQ(listed.dv_dt[a], searched.dv_dt[a]) << "particle " << i;
        ASSERT_EQ(listed.wall_stiffness, searched.wall_stiffness) << "particle " << i;
        pushed += searched.wall_stiffness > 0;
    }
    EXPECT_GT(pushed, 50) << "too few particles within the wall force's reach to test anything";

    VerletLists<Dim> short_rows(support, skin, true);
    short_rows.build(fluid.x, cells.ranges(), bodies, ListedWalls<Dim>{walls.data(), wall_cells.ranges(), 0.5 * dx - skin});  // rows within dx / 2
    long missed = 0;
    for (Index i = 0; i < fluid.size(); ++i) missed += force(short_rows, true, i).wall_stiffness != force(short_rows, false, i).wall_stiffness;
    EXPECT_GT(missed, 0);
}

TEST(VerletLists, WallRowsGiveTheWallSearchesForce2D) { expect_wall_rows_give_the_wall_searches_force<2>(); }
TEST(VerletLists, WallRowsGiveTheWallSearchesForce3D) { expect_wall_rows_give_the_wall_searches_force<3>(); }

TEST(VerletLists, GhostsOfTheNearWallParticlesAreAllTheGhosts2D) { expect_ghosts_of_the_near_wall_particles_are_all_the_ghosts<2>(); }
TEST(VerletLists, GhostsOfTheNearWallParticlesAreAllTheGhosts3D) { expect_ghosts_of_the_near_wall_particles_are_all_the_ghosts<3>(); }

std::filesystem::path run(const std::string& name, const char* scene, const std::vector<std::string>& overrides, int threads) {
    return test::run_with_particles(name, scene, overrides, threads);
}

long list_builds(const std::filesystem::path& run) {
    std::smatch m;
    const std::string json = test::read_file(run / "run.json");
    return std::regex_search(json, m, std::regex("\"neighbour_list_builds\": (\\d+)")) ? std::stol(m[1]) : -1;
}

using Case = test::SceneCase;

class VerletListRuns : public ::testing::TestWithParam<Case> {};

// About 100 steps, sampled every step: round-off has not yet grown into the flow's chaos. A skin of
// 1 % of 2h is outrun within a few steps, so a build missed shows as a missing pair.
TEST_P(VerletListRuns, AgreeWithTheCellSearchToRoundOffWhileBuildingAgain) {
    const Case& c = GetParam();
    for (int threads : {1, 2}) {
        const std::string tag = std::string(c.name) + "_t" + std::to_string(threads);
        const auto ref = run("lists_ref_" + tag, c.scene, c.overrides, threads);
        for (const char* skin : {"0.01", "0.1"}) {
            auto o = c.overrides;
            o.push_back("neighbours.search=verlet_lists");
            o.push_back(std::string("neighbours.skin=") + skin);
            const auto lists = run("lists_" + tag + "_" + skin, c.scene, o, threads);
            ASSERT_FALSE(test::final_particles(ref).empty()) << tag;
            EXPECT_TRUE(test::final_particles(lists) != test::final_particles(ref)) << "the search did not switch (" << tag << ")";
            EXPECT_LT(test::worst_relative_difference(lists, ref), 1e-9) << tag << " skin " << skin;
            EXPECT_GE(list_builds(lists), std::string(skin) == "0.01" ? 5 : 1) << tag << " skin " << skin;
        }
        auto once = c.overrides;
        once.push_back("neighbours.search=verlet_lists");
        once.push_back("neighbours.pair_evaluation=once");
        const auto pairs_once = run("lists_once_" + tag, c.scene, once, threads);
        EXPECT_LT(test::worst_relative_difference(pairs_once, ref), 1e-9) << tag << " pairs once";
        if (threads == 2) {  // ranges so short that a thread's rows reach past the next thread's range
            const auto five = run("lists_once_" + std::string(c.name) + "_t5", c.scene, once, 5);
            EXPECT_LT(test::worst_relative_difference(five, ref), 1e-9) << c.name << " pairs once, 5 threads";
        }
    }
    EXPECT_EQ(list_builds(run("lists_none_" + std::string(c.name), c.scene, c.overrides, 1)), -1)
        << "run.json names list builds of a run without lists";
}

TEST_P(VerletListRuns, RepeatExactlyOnTheSameThreadCount) {
    const Case& c = GetParam();
    auto o = c.overrides;
    o.push_back("neighbours.search=verlet_lists");
    const auto a = run(std::string("lists_a_") + c.name, c.scene, o, 2);
    const auto b = run(std::string("lists_b_") + c.name, c.scene, o, 2);
    EXPECT_TRUE(test::measurements(a) == test::measurements(b));
    ASSERT_FALSE(test::final_particles(a).empty());
    EXPECT_TRUE(test::final_particles(a) == test::final_particles(b)) << "the final states differ";
}

// Over the lists the Adami dummies' pressure comes from the fluid's own arrays, and sensors on the face
// read them and the block of dummies in turn: still water, where every sensor is wet from the start,
// reads the same as through the combined block to round-off, and the dummies' fields written with
// the final particles agree.
TEST(VerletLists, OnFaceSensorsReadTheDummiesAsTheCombinedBlockDoes) {
    const char* scene = "tests/scenes/still_water_adami_2d.toml";
    const std::vector<std::string> o{"end_time=0.05", "output_interval=0.05", "measurements.sampling_interval=0.001",
                                     "density_diffusion.model=fourtakas_2019", "artificial_viscosity.alpha=0.01"};
    const auto ref = run("lists_adami_ref", scene, o, 2);
    auto listed = o;
    listed.push_back("neighbours.search=verlet_lists");
    listed.push_back("neighbours.pair_evaluation=once");
    const auto lists = run("lists_adami", scene, listed, 2);
    const auto p = test::read_csv(lists / "measurements" / "pressure.csv");
    for (const char* sensor : {"P_wall [Pa]", "P_floor [Pa]"})
        for (double v : p.column(sensor)) ASSERT_GT(v, 500.0) << sensor << ": dry, so the sensor tests nothing";
    EXPECT_TRUE(test::final_particles(lists) != test::final_particles(ref)) << "the search did not switch";
    EXPECT_LT(test::worst_relative_difference(lists, ref), 1e-9);
    // The final pressures by particle id (the lists keep the fluid in their build's order): the dummies'
    // come from the lists' block, the combined block's in the reference.
    auto pressure_by_id = [](const std::filesystem::path& run) {
        const auto poly = test::read_vtp(run / "particles" / "particles_000001.vtp");
        vtkPointData* pd = poly->GetPointData();
        std::map<long, std::pair<double, int>> p;
        for (vtkIdType k = 0; k < poly->GetNumberOfPoints(); ++k)
            p[static_cast<long>(pd->GetArray("id")->GetTuple1(k))] = {pd->GetArray("pressure")->GetTuple1(k),
                                                                     static_cast<int>(pd->GetArray("kind")->GetTuple1(k))};
        return p;
    };
    const auto a = pressure_by_id(lists), b = pressure_by_id(ref);
    ASSERT_EQ(a.size(), b.size());
    double worst = 0;
    long dummies_wet = 0;
    for (const auto& [id, pk] : b) {
        ASSERT_TRUE(a.count(id)) << "particle " << id;
        worst = std::max(worst, std::abs(a.at(id).first - pk.first));
        dummies_wet += pk.second == 2 && pk.first > 500.0;
    }
    EXPECT_GT(dummies_wet, 50) << "too few dummies carry a pressure to test them";
    EXPECT_LT(worst, 1e-6) << "Pa: the particles' and dummies' final pressures";
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, VerletListRuns,
    ::testing::Values(
        Case{"default_2d", "scenes/dam_break_obstacle_2d.toml",
             {"particle_spacing=0.008", "end_time=0.01", "output_interval=0.01"}},
        Case{"modern_2d", "scenes/dam_break_obstacle_2d_modern.toml",
             {"particle_spacing=0.008", "end_time=0.01", "output_interval=0.01"}},
        // shifting reads the lists' fluid view and ghost + dummy block, or the combined block
        Case{"shifting_2d", "scenes/dam_break_obstacle_2d_modern.toml",
             {"particle_spacing=0.008", "end_time=0.01", "output_interval=0.01", "shifting.model=lind_2012"}},
        Case{"predictor_corrector_2d", "scenes/dam_break_obstacle_2d.toml",
             {"particle_spacing=0.008", "end_time=0.01", "output_interval=0.01", "time_stepping.scheme=predictor_corrector"}},
        Case{"two_step_2d", "scenes/dam_break_obstacle_2d_modern.toml",
             {"particle_spacing=0.008", "end_time=0.01", "output_interval=0.01", "time_stepping.scheme=two_step_verlet"}},
        Case{"tall_3d", "scenes/tall_column_3d.toml", {"particle_spacing=0.05", "end_time=0.05", "output_interval=0.05"}}),
    [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace surge
