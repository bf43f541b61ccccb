// SPDX-License-Identifier: BSD-3-Clause
// Short versions of the stability hard cases 1, 2 and 4 (stability/README.md; `make stability` runs
// the long ones). Total energy is kinetic + potential + elastic (diagnostics.csv); each test also runs
// the variant the property fails for, so the check is shown to bite.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "scene/scene.hpp"
#include "solver/run_scene.hpp"
#include "support/csv.hpp"
#include "support/paths.hpp"

namespace surge {
namespace {

// An impact at speed v compresses by at most the water-hammer p = rho0 c0 v, drho/rho0 = v/c0; the
// fastest a collapsing column gets is the Ritter front speed 2 sqrt(g H), and c0 = sqrt(200 g H), so
// drho/rho0 <= 2 / sqrt(200) = 0.141.
constexpr double water_hammer_bound = 0.141;

struct EnergyRecord {
    std::vector<double> t, E, mass, lost, max_speed, density_error;

    double rise() const {  // largest (E - E0) / E0
        double m = 0;
        for (double e : E) m = std::max(m, (e - E.front()) / E.front());
        return m;
    }
};

EnergyRecord run_and_read(const std::string& scene, const std::string& name, std::vector<std::string> sets) {
    const Scene s = read_scene(test::source(scene), sets);
    RunOptions opts;
    opts.output = test::fresh_output(name);
    opts.write_particles = false;
    run_scene(s, opts);
    const auto d = test::read_csv(opts.output / "measurements" / "diagnostics.csv");
    EnergyRecord r;
    r.t = d.column("time [s]");
    const auto& ke = d.column("kinetic_energy [J]");
    const auto& pe = d.column("potential_energy [J]");
    const auto& ee = d.column("elastic_energy [J]");
    for (std::size_t k = 0; k < ke.size(); ++k) r.E.push_back(ke[k] + pe[k] + ee[k]);
    r.mass = d.column("mass [kg]");
    r.lost = d.column("particles_lost [-]");
    r.max_speed = d.column("max_speed [m/s]");
    r.density_error = d.column("max_density_error [-]");
    return r;
}

// Case 1, 3 s of the 20 s: with Verlet (the default) the total energy of still water stays put
// (measured 2e-7); the predictor-corrector gains energy (measured +1.1e-3 at 3 s) and, without
// dissipation, blows up after 11 s (stability/README.md). The guard rails stop a run whose
// particle crosses a wall, so surviving also means none did.
TEST(Stability, StillWaterKeepsItsEnergyWithVerletAndGainsWithThePredictorCorrector) {
    const std::string scene = "stability/still_water_2d.toml";
    const EnergyRecord verlet = run_and_read(scene, "stab_still_verlet", {"end_time=3", "output_interval=0.1"});
    const EnergyRecord pc = run_and_read(scene, "stab_still_pc",
                                         {"end_time=3", "output_interval=0.1", "time_stepping.scheme=predictor_corrector"});
    ASSERT_GE(verlet.t.size(), 30u);
    EXPECT_LT(verlet.rise(), 1e-5);
    EXPECT_GT(pc.rise(), 1e-4) << "the control: the predictor-corrector should gain energy here";
    RecordProperty("energy_rise_verlet", std::to_string(verlet.rise()));
    RecordProperty("energy_rise_predictor_corrector", std::to_string(pc.rise()));
    for (double m : verlet.mass) EXPECT_EQ(m, verlet.mass.front());
}

// The two-step Verlet's first-order steps amplify undamped oscillations, so with the paper's terms 3 s
// of still water gain energy (measured +13 %), and with alpha = 0.01 they do not (measured +7e-7):
// why the scheme warns without dissipation (stability/README.md).
TEST(Stability, TwoStepVerletKeepsStillWaterOnlyWithDissipation) {
    const std::string scene = "stability/still_water_2d.toml";
    const std::vector<std::string> sets = {"end_time=3", "output_interval=0.1", "time_stepping.scheme=two_step_verlet"};
    std::vector<std::string> damped_sets = sets;
    damped_sets.push_back("artificial_viscosity.alpha=0.01");
    const EnergyRecord undamped = run_and_read(scene, "stab_still_two_step", sets);
    const EnergyRecord damped = run_and_read(scene, "stab_still_two_step_av", damped_sets);
    ASSERT_GE(damped.t.size(), 30u);
    EXPECT_LT(damped.rise(), 1e-5);
    EXPECT_GT(undamped.rise(), 1e-2) << "the control: without dissipation the first-order steps should add energy";
    RecordProperty("energy_rise_two_step", std::to_string(undamped.rise()));
    RecordProperty("energy_rise_two_step_alpha_0_01", std::to_string(damped.rise()));
    for (double m : damped.mass) EXPECT_EQ(m, damped.mass.front());
}

// Case 2, the first 0.6 s (collapse and the impact on the far wall at 0.25 s): the run survives;
// without XSPH the total energy never rises above its start (measured: 0); XSPH (epsilon = 0.5, the
// paper's baseline) adds energy in the impact (measured +1.9 %), the source of the wall-impact
// failures of the long runs.
TEST(Stability, TallColumnImpactConservesEnergyWithoutXsph) {
    const std::string scene = "stability/tall_narrow_column_2d.toml";
    const std::vector<std::string> sets = {"end_time=0.6", "output_interval=0.01"};
    std::vector<std::string> no_xsph = sets;
    no_xsph.push_back("xsph.epsilon=0");
    const EnergyRecord plain = run_and_read(scene, "stab_column_noxsph", no_xsph);
    const EnergyRecord xsph = run_and_read(scene, "stab_column_xsph", sets);
    ASSERT_GE(plain.t.size(), 60u);
    EXPECT_GT(plain.max_speed.back(), 1.0);  // it did collapse
    EXPECT_LE(plain.rise(), 1e-6);
    EXPECT_GT(xsph.rise(), 1e-3) << "the control: XSPH should add energy in the impact";
    EXPECT_LT(*std::max_element(plain.density_error.begin(), plain.density_error.end()), water_hammer_bound);  // 0.093
    // Mass changes only by particles that left over the open top (masses differ by the hydrostatic
    // density they started with, by under 1 %).
    const double removed = plain.mass.front() - plain.mass.back(), m_mean = plain.mass.front() / 1600.0;
    EXPECT_NEAR(removed, plain.lost.back() * m_mean, 0.01 * plain.lost.back() * m_mean + 1e-12);
    EXPECT_LE(plain.lost.back(), 5.0);
    RecordProperty("energy_rise_xsph", std::to_string(xsph.rise()));
}

// Case 4: an inviscid dam break (nu = 0, no artificial viscosity) runs through the impact on the obstacle
// with its density within the water-hammer bound; the same inviscid run with a sound speed far too low for its
// surge is noticed and stopped with a diagnosis, its last state written. (Its energy: the long run's row
// in the stability report; XSPH adds some at the impact, as in case 2.)
TEST(Stability, InviscidDamBreakRunsAndItsBlowUpIsCaught) {
    const std::string scene = "scenes/dam_break_obstacle_2d.toml";
    const std::vector<std::string> inviscid = {"water.kinematic_viscosity=0", "particle_spacing=0.006",
                                               "end_time=0.3", "output_interval=0.01"};
    const EnergyRecord r = run_and_read(scene, "stab_inviscid", inviscid);
    EXPECT_NEAR(r.t.back(), 0.3, 0.011);
    EXPECT_LT(*std::max_element(r.density_error.begin(), r.density_error.end()), water_hammer_bound);  // 0.061
    RecordProperty("energy_rise", std::to_string(r.rise()));

    std::vector<std::string> blow_up = inviscid;
    blow_up.push_back("equation_of_state.sound_speed=2");
    const Scene s = read_scene(test::source(scene), blow_up);
    RunOptions opts;
    opts.output = test::fresh_output("stab_inviscid_blowup");
    opts.write_particles = true;
    try {
        run_scene(s, opts);
        FAIL() << "an inviscid run at Mach ~1 went on";
    } catch (const InstabilityError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("run stopped at step "), std::string::npos) << m;
        EXPECT_NE(m.find("particle id "), std::string::npos) << m;
        EXPECT_NE(m.find("likely cause: "), std::string::npos) << m;
    }
    std::ifstream in(opts.output / "run.json");
    const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(json.find("\"status\": \"unstable\""), std::string::npos) << json;
}

}  // namespace
}  // namespace surge
