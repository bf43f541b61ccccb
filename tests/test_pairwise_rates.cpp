// SPDX-License-Identifier: BSD-3-Clause
// [neighbours] pair_evaluation = "once" (solver/pairwise_rates.hpp): the j side of a pair, made by
// swapped(), is bit for bit what j's own neighbour loop gives, and so are both sides evaluated side by
// side in the lanes of Double2; whole runs agree with the per-particle pass to round-off and differ from
// it (the mode really switches); the same thread count repeats a run exactly; the device pipeline
// refuses it.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <random>

#include "core/error.hpp"
#include "pair_sample.hpp"
#include "scene/scene.hpp"
#include "solver/pair_both_sides.hpp"
#include "solver/run_scene.hpp"
#include "support/csv.hpp"
#include "support/paths.hpp"
#include "support/run_difference.hpp"
#include "support/run_files.hpp"

namespace surge {
namespace {

// The sample from j's side: j becomes the particle, i its fluid neighbour.
template <int Dim>
PairSample<Dim> seen_from_j(const PairSample<Dim>& s, Real m_i) {
    PairSample<Dim> t;
    t.i = particle_ref(s.x_j, s.v_j, s.rho_j, s.p_j);
    t.x_j = s.i.x;
    t.v_j = s.i.v;
    t.m_j = m_i;
    t.rho_j = s.i.rho;
    t.p_j = s.i.p;
    t.j_is_boundary = false;
    return t;
}

template <int Dim, class PhysicsT>
void expect_swapped_is_js_own_pair(const PhysicsT& phys) {
    int checked = 0;
    for (PairSample<Dim> s : random_pair_samples<Dim>(2000, 11)) {
        s.j_is_boundary = false;  // only fluid pairs are evaluated once
        const Real m_i = s.m_j * 1.03;
        SourceOf<Dim> j{s.v_j, s.m_j, s.rho_j, s.p_j, s.p_j / (s.rho_j * s.rho_j), false};
        const Vec<Dim> r_ij = s.i.x - s.x_j;
        FluidRates<Dim> from_swap;
        phys.pair(from_swap, swapped(make_pair(phys, s.i, j, r_ij, r_ij.squaredNorm()), m_i));
        const FluidRates<Dim> own = pair_rates<Real>(phys, seen_from_j(s, m_i));
        for (int a = 0; a < Dim; ++a) {
            ASSERT_EQ(from_swap.dv_dt[a], own.dv_dt[a]) << "pair " << checked;
            ASSERT_EQ(from_swap.xsph_dv[a], own.xsph_dv[a]) << "pair " << checked;
        }
        ASSERT_EQ(from_swap.drho_dt, own.drho_dt) << "pair " << checked;
        ++checked;
    }
    EXPECT_EQ(checked, 2000);
}

TEST(PairwiseRates, SwappedPairGivesJsOwnContributionBaseline2D) { expect_swapped_is_js_own_pair<2>(baseline_physics<2>()); }
TEST(PairwiseRates, SwappedPairGivesJsOwnContributionModern3D) { expect_swapped_is_js_own_pair<3>(modern_physics<3>()); }

// The swap must exchange every field a term reads: with one left out, the comparison above fails.
TEST(PairwiseRates, TheComparisonSeesAFieldLeftUnswapped) {
    const auto phys = modern_physics<2>();
    PairSample<2> s = random_pair_samples<2>(1, 5)[0];
    s.j_is_boundary = false;
    SourceOf<2> j{s.v_j, s.m_j, s.rho_j, s.p_j, s.p_j / (s.rho_j * s.rho_j), false};
    const Vec<2> r_ij = s.i.x - s.x_j;
    Pair<2> q = swapped(make_pair(phys, s.i, j, r_ij, r_ij.squaredNorm()), s.m_j);
    std::swap(q.p_i, q.p_j);  // as if swapped() had forgotten the pressures (Fourtakas' rho^H reads p_i)
    FluidRates<2> wrong;
    phys.pair(wrong, q);
    const FluidRates<2> own = pair_rates<Real>(phys, seen_from_j(s, s.m_j));
    EXPECT_NE(wrong.drho_dt, own.drho_dt);
}

// Rates with every field set, as a pass's running sums are.
template <int Dim>
FluidRates<Dim> some_rates(std::mt19937& rng) {
    std::uniform_real_distribution<Real> u(-50, 50);
    FluidRates<Dim> r;
    for (int a = 0; a < Dim; ++a) {
        r.dv_dt[a] = u(rng);
        r.xsph_dv[a] = 1e-3 * u(rng);
    }
    r.drho_dt = 10 * u(rng);
    r.wall_stiffness = std::abs(u(rng));
    return r;
}

template <int Dim>
void expect_same_bits(const FluidRates<Dim>& a, const FluidRates<Dim>& b, int k) {
    for (int c = 0; c < Dim; ++c) {
        ASSERT_EQ(a.dv_dt[c], b.dv_dt[c]) << "pair " << k;
        ASSERT_EQ(a.xsph_dv[c], b.xsph_dv[c]) << "pair " << k;
    }
    ASSERT_EQ(a.drho_dt, b.drho_dt) << "pair " << k;
    ASSERT_EQ(a.wall_stiffness, b.wall_stiffness) << "pair " << k;
}

// The two sides in the two lanes of Double2 (solver/pair_both_sides.hpp) leave i's and j's sums exactly as
// the two evaluations in Real do, for unequal masses and for both kinds of pass.
template <RatesOf What, int Dim, class PhysicsT>
void expect_both_sides_are_the_two_evaluations(const PhysicsT& phys) {
    std::mt19937 rng(17);
    int checked = 0;
    for (PairSample<Dim> s : random_pair_samples<Dim>(2000, 23)) {
        s.j_is_boundary = false;
        const Real m_i = s.m_j * 1.03;
        SourceOf<Dim> j{s.v_j, s.m_j, s.rho_j, s.p_j, s.p_j / (s.rho_j * s.rho_j), false};
        const Vec<Dim> r_ij = s.i.x - s.x_j;
        const Pair<Dim> q = make_pair(phys, s.i, j, r_ij, r_ij.squaredNorm());
        FluidRates<Dim> acc_i = some_rates<Dim>(rng), acc_j = some_rates<Dim>(rng);
        FluidRates<Dim> ref_i = acc_i, ref_j = acc_j;
        add_pair<What>(phys, ref_i, q);
        add_pair<What>(phys, ref_j, swapped(q, m_i));
        add_pair_both_sides<What>(phys, acc_i, acc_j, q, m_i);
        expect_same_bits(acc_i, ref_i, checked);
        expect_same_bits(acc_j, ref_j, checked);
        ++checked;
    }
    EXPECT_EQ(checked, 2000);
}

TEST(PairwiseRates, BothSidesInLanesAreTheTwoEvaluationsBaseline2D) {
    expect_both_sides_are_the_two_evaluations<RatesOf::all, 2>(baseline_physics<2>());
    expect_both_sides_are_the_two_evaluations<RatesOf::density, 2>(baseline_physics<2>());
}
TEST(PairwiseRates, BothSidesInLanesAreTheTwoEvaluationsModern3D) {
    expect_both_sides_are_the_two_evaluations<RatesOf::all, 3>(modern_physics<3>());
    expect_both_sides_are_the_two_evaluations<RatesOf::density, 3>(modern_physics<3>());
}

// The comparison sees a lane that is not j's side: j given i's own side of the pair differs.
TEST(PairwiseRates, TheLaneComparisonSeesTheWrongSide) {
    const auto phys = modern_physics<2>();
    PairSample<2> s = random_pair_samples<2>(1, 5)[0];
    SourceOf<2> j{s.v_j, s.m_j, s.rho_j, s.p_j, s.p_j / (s.rho_j * s.rho_j), false};
    const Vec<2> r_ij = s.i.x - s.x_j;
    const Pair<2> q = make_pair(phys, s.i, j, r_ij, r_ij.squaredNorm());
    FluidRates<2> acc_i, acc_j, wrong_j;
    add_pair_both_sides<RatesOf::all>(phys, acc_i, acc_j, q, s.m_j);
    add_pair<RatesOf::all>(phys, wrong_j, q);
    EXPECT_NE(acc_j.dv_dt[0], wrong_j.dv_dt[0]);
    EXPECT_NE(acc_j.drho_dt, wrong_j.drho_dt);
}

std::filesystem::path run(const std::string& name, const char* scene, std::vector<std::string> overrides,
                          const char* pairs, int threads) {
    overrides.push_back(std::string("neighbours.pair_evaluation=") + pairs);
    return test::run_with_particles(name, scene, overrides, threads);
}

using Case = test::SceneCase;

class PairwiseRuns : public ::testing::TestWithParam<Case> {};

// About 100 steps, sampled every step: round-off has not yet grown into the flow's chaos (bench/README.md).
TEST_P(PairwiseRuns, AgreeWithThePerParticlePassToRoundOff) {
    const Case& c = GetParam();
    for (int threads : {1, 2}) {
        const std::string tag = std::string(c.name) + "_t" + std::to_string(threads);
        const auto ref = run("pairwise_ref_" + tag, c.scene, c.overrides, "per_particle", threads);
        const auto once = run("pairwise_once_" + tag, c.scene, c.overrides, "once", threads);
        ASSERT_FALSE(test::final_particles(ref).empty()) << tag;
        EXPECT_TRUE(test::final_particles(once) != test::final_particles(ref)) << "the mode did not switch (" << tag << ")";
        EXPECT_LT(test::worst_relative_difference(once, ref), 1e-9) << tag;
    }
}

TEST_P(PairwiseRuns, RepeatExactlyOnTheSameThreadCount) {
    const Case& c = GetParam();
    const auto a = run(std::string("pairwise_a_") + c.name, c.scene, c.overrides, "once", 2);
    const auto b = run(std::string("pairwise_b_") + c.name, c.scene, c.overrides, "once", 2);
    EXPECT_TRUE(test::measurements(a) == test::measurements(b));
    ASSERT_FALSE(test::final_particles(a).empty());
    EXPECT_TRUE(test::final_particles(a) == test::final_particles(b)) << "the final states differ";
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, PairwiseRuns,
    ::testing::Values(
        Case{"default_2d", "scenes/dam_break_obstacle_2d.toml",
             {"particle_spacing=0.008", "end_time=0.01", "output_interval=0.01"}},
        Case{"modern_2d", "scenes/dam_break_obstacle_2d_modern.toml",
             {"particle_spacing=0.008", "end_time=0.01", "output_interval=0.01"}},
        Case{"tall_3d", "scenes/tall_column_3d.toml", {"particle_spacing=0.05", "end_time=0.05", "output_interval=0.05"}}),
    [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

TEST(PairwiseRates, TheDevicePipelineRefusesIt) {
    RunOptions o;
    o.output = test::fresh_output("pairwise_device");
    o.build_id = "test-build";
    o.device = Device::host;
    const Scene scene = read_scene(test::source("scenes/dam_break_obstacle_2d.toml"),
                                   {"particle_spacing=0.01", "end_time=0.01", "neighbours.pair_evaluation=once"});
    try {
        run_scene(scene, o);
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("neighbours.pair_evaluation"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(o.output / "run.json"));
}

TEST(PairwiseRates, AnUnknownModeIsRefusedNamingTheKey) {
    try {
        read_scene(test::source("scenes/dam_break_obstacle_2d.toml"), {"neighbours.pair_evaluation=twice"});
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        const std::string w = e.what();
        EXPECT_NE(w.find("pair_evaluation"), std::string::npos) << w;
        EXPECT_NE(w.find("once"), std::string::npos) << w;
    }
}

}  // namespace
}  // namespace surge
