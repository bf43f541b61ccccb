// SPDX-License-Identifier: BSD-3-Clause
// `surge run --profile`'s closing lines: the phase table, and the neighbour count of the final state,
// which over Verlet lists without wall dummies reads a combined source block the pass does not gather.
#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "solver/run_scene.hpp"
#include "support/paths.hpp"

namespace surge {
namespace {

// The neighbour count --profile prints for a run of the default scene at dx = 8 mm (-1: none printed).
double profiled_neighbours(const std::string& name, const std::vector<std::string>& overrides) {
    RunOptions o;
    o.output = test::fresh_output(name);
    o.write_particles = false;
    o.build_id = "test-build";
    o.profile = true;
    std::ostringstream log;
    o.log = &log;
    run_scene(read_scene(test::source("scenes/dam_break_obstacle_2d.toml"), overrides), o);
    std::smatch m;
    const std::string text = log.str();
    EXPECT_NE(text.find("profile (wall time per phase)"), std::string::npos) << name;
    return std::regex_search(text, m, std::regex("within 2h\\): ([0-9.]+)")) ? std::stod(m[1]) : -1;
}

TEST(Profile, CountsTheFinalStatesNeighboursOverVerletLists) {
    const std::vector<std::string> base{"particle_spacing=0.008", "end_time=0.01", "output_interval=0.01"};
    auto listed = base;
    listed.push_back("neighbours.search=verlet_lists");
    listed.push_back("time_stepping.scheme=two_step_verlet");
    auto cells = base;
    cells.push_back("time_stepping.scheme=two_step_verlet");
    const double n_cells = profiled_neighbours("profile_cells", cells);
    ASSERT_GT(n_cells, 10.0);
    // The two final states differ by round-off, which may carry a pair across 2h: 0.002 a pair here.
    EXPECT_NEAR(profiled_neighbours("profile_lists", listed), n_cells, 0.01);
}

}  // namespace
}  // namespace surge
