// SPDX-License-Identifier: BSD-3-Clause
// Chooses the physics types once, from the scene, and runs the instantiated solver. Compiled once per
// dimension (run_scene_2d.cpp, run_scene_3d.cpp).
#pragma once

#include <cmath>
#include <stdexcept>
#include <variant>

#include "interactions/artificial_viscosity.hpp"
#include "interactions/density_diffusion.hpp"
#include "interactions/density_diffusion_fourtakas.hpp"
#include "interactions/laminar_viscosity.hpp"
#include "interactions/xsph.hpp"
#include "kernels/cubic_spline.hpp"
#include "kernels/wendland_c2.hpp"
#include "solver/physics.hpp"
#include "solver/resume.hpp"
#include "solver/run_loop.hpp"
#include "solver/run_on_device.hpp"
#include "solver/run_scene.hpp"
#include "solver/simulation.hpp"
#include "solver/startup_checks.hpp"
#include "surge_version.hpp"

namespace surge {

template <int Dim>
using KernelChoice = std::variant<CubicSpline<Dim>, WendlandC2<Dim>>;
using ViscosityChoice = std::variant<Off, LaminarViscosityLoShao2002>;
using ArtificialViscosityChoice = std::variant<Off, ArtificialViscosityMonaghan1992>;
using XsphChoice = std::variant<Off, XsphMonaghan1989>;
using DensityDiffusionChoice = std::variant<Off, DensityDiffusionMolteni2009, DensityDiffusionFourtakas2019>;

template <int Dim>
RunSummary run_scene_in(const Scene& scene, const RunOptions& opts, Checkpoint* resume) {
    const PhysicsChoice& ph = scene.physics;
    const double dx = scene.particle_spacing;
    const double h = ph.smoothing_length_ratio * dx;
    const double g = scene.gravity;
    const double H = initial_depth(scene);
    const double c0 = ph.sound_speed.value_or(std::sqrt(200.0 * g * H));
    const double eta2 = 0.01 * h * h;
    const Tait eos(TaitParams{scene.density, c0, ph.gamma, ph.free_surface_ratio, ph.negative_pressure});

    InitialState<Dim> init = build_initial_state<Dim>(scene, eos);

    GhostMaker<Dim> ghosts;
    ghosts.reach = 2.0 * h;
    ghosts.velocity = ph.ghosts == GhostKind::opposite_velocity ? GhostVelocity::opposite : GhostVelocity::mirrored;
    if (ph.ghosts != GhostKind::none) ghosts.planes = mirror_planes(init.bodies);

    const LennardJonesWall lj{ph.wall_strength.value_or(5.0 * g * H), ph.wall_r0.value_or(dx)};
    const TimeStepLimits limits{scene.time_stepping.courant, scene.time_stepping.force,
                                scene.time_stepping.viscous, h, c0,
                                ph.viscosity == ViscosityKind::none ? 0.0 : scene.kinematic_viscosity};
    RunContext<Dim> ctx;
    ctx.tank = init.bodies.front().box;
    ctx.diagnostics = DiagnosticsParams{g, eos};
    ctx.escape = EscapeParams{0.5 * dx, scene.open_top, init.domain.hi[Dim - 1]};
    for (std::size_t k = 1; k < init.bodies.size(); ++k) ctx.obstacles.push_back(init.bodies[k].box);
    ctx.density_band = 0.5;
    ctx.max_speed = c0;
    ctx.min_dt = 1e-3 * limits.courant * h / c0;
    ctx.engine_version = SURGE_VERSION;
    ctx.identity = checkpoint_identity(scene, opts);

    Vec<Dim> gravity = Vec<Dim>::Zero();
    gravity[Dim - 1] = -g;

    KernelChoice<Dim> kernel = ph.kernel == KernelKind::wendland_c2 ? KernelChoice<Dim>(WendlandC2<Dim>(h))
                                                                    : KernelChoice<Dim>(CubicSpline<Dim>(h));
    ViscosityChoice viscosity = Off{};
    if (ph.viscosity == ViscosityKind::lo_shao_2002)
        viscosity = LaminarViscosityLoShao2002{scene.kinematic_viscosity, eta2};
    ArtificialViscosityChoice av = Off{};
    if (ph.artificial_viscosity)
        av = ArtificialViscosityMonaghan1992{ph.artificial_viscosity->alpha, ph.artificial_viscosity->beta, c0, h, eta2};
    XsphChoice xsph = Off{};
    if (ph.xsph_epsilon) xsph = XsphMonaghan1989{*ph.xsph_epsilon, ph.xsph_fluid_only};
    // Still water's density difference between heights, for the hydrostatic corrections.
    const HydrostaticOffset rho_H{g / (c0 * c0 * scene.density), 1.0 / eos.B};
    DensityDiffusionChoice dd = Off{};
    if (ph.density_diffusion == DensityDiffusionKind::molteni_colagrossi_2009)
        dd = DensityDiffusionMolteni2009{*ph.density_diffusion_delta, h, c0, eta2};
    if (ph.density_diffusion == DensityDiffusionKind::fourtakas_2019)
        dd = DensityDiffusionFourtakas2019{*ph.density_diffusion_delta, h, c0, eta2, rho_H};
    StepCorrections corrections;
    if (const auto& dr = ph.density_reinitialisation)
        corrections.density_filter = ShepardDensityFilter{dr->every, dr->hydrostatic_correction ? rho_H : HydrostaticOffset{0, 1.0 / eos.B}};
    if (const auto& sh = ph.shifting)
        corrections.shifting = ParticleShiftingLind2012{sh->coefficient, sh->free_surface_threshold, sh->max_shift * dx};

    if (opts.log) {
        auto& log = *opts.log;
        log << "surge " << SURGE_VERSION << ": scene " << scene.name << " (" << Dim << "D), dx = " << dx
            << " m, h = " << h << " m, c0 = " << c0 << " m/s (H = " << H << " m), B = " << eos.B << " Pa\n";
        for (const std::string& note : init.notes) log << "  " << note << "\n";
        for (const std::string& w : startup_warnings(scene, StartupFacts{h, c0, H})) log << "  warning: " << w << "\n";
        log << "  " << init.fluid.size() << " fluid particles, " << init.walls.x.size() << " wall particles (Type I)"
            << (ghosts.planes.empty() ? ", no ghosts" : ", mirror ghosts (Type II)");
        if (!init.dummies.x.empty()) log << ", " << init.dummies.x.size() << " wall dummies (Adami et al. 2012)";
        log << "\n";
    }

    return std::visit(
        [&](const auto& k, const auto& v, const auto& a, const auto& x, const auto& d) {
            using P = Physics<Dim, std::decay_t<decltype(k)>, std::decay_t<decltype(v)>, std::decay_t<decltype(a)>,
                              std::decay_t<decltype(x)>, std::decay_t<decltype(d)>>;
            P phys{k, v, a, x, d, eos, lj, gravity};
            Simulation<P> sim(phys, std::move(init), ghosts, limits,
                              TimeSchemeChoice{scene.time_stepping.scheme, scene.time_stepping.euler_every}, corrections,
                              NeighbourChoice{scene.neighbours.pair_evaluation, scene.neighbours.search, scene.neighbours.skin});
            if (opts.device != Device::cpu) {
                // The device pipeline is compiled apart (solver/run_on_device.cpp), for its physics only.
                if constexpr (on_device<P>) return run_on_device(std::move(sim), scene, opts, ctx, resume);
                else throw std::logic_error("no device pipeline for this physics (device_refusal should have refused it)");
            }
            if (resume) sim.archive(resume->body);
            return RunLoop<Simulation<P>>(sim, scene, opts, ctx, resume ? &resume->body : nullptr).run();
        },
        kernel, viscosity, av, xsph, dd);
}

}  // namespace surge
