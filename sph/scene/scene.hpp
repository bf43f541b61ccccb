// SPDX-License-Identifier: BSD-3-Clause
// A scene as read from its TOML file: geometry, physics choices, output and measurements, in SI units.
// The keys, their units and defaults are documented in scenes/README.md.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "integrate/time_scheme.hpp"
#include "neighbours/neighbour_search.hpp"

namespace surge {

using Point = std::array<double, 3>;  // the first `dimensions` entries are used

enum class FluidFill { whole_spacings, exact };

struct FluidBlock {
    Point lo{}, hi{};                          // [m]
    FluidFill fill = FluidFill::whole_spacings;  // exact: n = round(L/dx) per axis at spacing L/n
    std::optional<double> needs_spacing;       // [m] left out when particle_spacing is coarser
};

struct Obstacle {
    std::string name;
    Point lo{}, hi{};  // [m]
};

enum class KernelKind { cubic_spline, wendland_c2 };
enum class ViscosityKind { none, lo_shao_2002 };
enum class GhostKind { none, mirrored_velocity, opposite_velocity };
enum class DensityDiffusionKind { none, molteni_colagrossi_2009, fourtakas_2019 };

struct DensityReinitialisation {
    int every = 30;                     // steps between Shepard filters [-]
    bool hydrostatic_correction = true; // neighbours referred to i's height (Fourtakas et al. 2019)
};

struct ShiftingParams {
    double coefficient = 2.0;             // A in D = A h |v| dt [-] (DualSPHysics' default)
    double free_surface_threshold = 1.5;  // div r at and below which a particle is on the free surface [-]
    double max_shift = 0.1;               // largest shift in a step, a fraction of dx [-]
};

struct ArtificialViscosityParams {
    double alpha = 0.0;  // [-]
    double beta = 0.0;   // [-]
};

struct PhysicsChoice {
    KernelKind kernel = KernelKind::cubic_spline;
    double smoothing_length_ratio = 1.3;            // h / dx [-]
    double gamma = 7.0;                             // [-]
    std::optional<double> sound_speed;              // [m/s]; default sqrt(200 g H)
    double free_surface_ratio = 0.0;                // beta [-]; 0 = no free-surface flag
    bool negative_pressure = true;                  // Tait tension below rho0 kept
    ViscosityKind viscosity = ViscosityKind::none;
    std::optional<ArtificialViscosityParams> artificial_viscosity;
    std::optional<double> xsph_epsilon;             // [-]
    bool xsph_fluid_only = false;                   // XSPH over fluid neighbours only (no ghosts)
    DensityDiffusionKind density_diffusion = DensityDiffusionKind::none;
    std::optional<double> density_diffusion_delta;  // [-]
    std::optional<DensityReinitialisation> density_reinitialisation;
    std::optional<ShiftingParams> shifting;         // Lind et al. 2012 particle shifting
    bool repulsive_wall = false;                    // Type I particles
    std::optional<double> wall_r0;                  // [m]; default dx
    std::optional<double> wall_strength;            // D [m^2/s^2]; default 5 g H
    GhostKind ghosts = GhostKind::none;             // Type II particles
    bool pressure_walls = false;                    // Adami et al. 2012 wall dummies
};

struct TimeStepping {
    TimeScheme scheme = TimeScheme::verlet;
    int euler_every = TimeSchemeChoice{}.euler_every;  // two_step_verlet: a first-order step every N steps [-]
    double courant = 0.2;   // dt <= courant h / (c0 + max|v|)
    double force = 0.25;    // dt <= force sqrt(h / max|a|)
    double viscous = 0.125; // dt <= viscous h^2 / nu
};

struct NeighbourOptions {
    PairEvaluation pair_evaluation = PairEvaluation::per_particle;
    NeighbourSearch search = NeighbourSearch::cells;
    double skin = NeighbourChoice{}.skin;  // verlet_lists: fraction of the support radius 2h [-]
};

struct SurgeFrontSpec {
    double height = 0.0;    // [m] band above the floor
    int min_neighbours = 4; // [-] fewer fluid neighbours: a detached droplet
};

// How a pressure sensor reads: the kernel interpolation of the fluid's pressure at the wall
// (measure/pressure_sensor.hpp), or the wall's load, the fluid's force on the face per area around the
// point (measure/wall_force_sensor.hpp).
enum class PressureReading { kernel, wall_force };

struct PressureSensorSpec {
    std::string name;
    Point point{};   // [m] on the wall
    Point normal{};  // [-] unit, into the fluid
    PressureReading reading = PressureReading::kernel;
};

struct GaugeSpec {
    std::string name;
    Point position{};  // [m] x (and y in 3D); the vertical coordinate is ignored
};

struct VelocityProbeSpec {
    std::string name;
    Point point{};   // [m]
    int component = 0;
};

struct MeasurementSpec {
    double sampling_interval = 0.0;  // [s]; 0 = every step
    std::optional<SurgeFrontSpec> surge_front;
    std::vector<PressureSensorSpec> pressure;
    std::vector<std::string> force_bodies;
    std::vector<GaugeSpec> gauges;
    std::vector<VelocityProbeSpec> velocity;
};

struct Scene {
    std::filesystem::path file;
    std::string name;          // file stem
    std::string description;
    // The scene as read, --set overrides applied, less end_time: what a resumed run must match.
    std::string canonical;
    int dimensions = 2;
    double particle_spacing = 0;  // dx [m]
    double end_time = 0;          // [s]
    double output_interval = 0;   // [s]

    Point tank_size{};  // [m], lower corner at the origin
    bool open_top = true;
    std::vector<FluidBlock> fluid;
    std::vector<Obstacle> obstacles;

    double density = 1000.0;             // rho0 [kg/m^3]
    double kinematic_viscosity = 1e-6;   // nu [m^2/s]
    double gravity = 9.81;               // [m/s^2], along -z (3D) or -y (2D)

    PhysicsChoice physics;
    TimeStepping time_stepping;
    NeighbourOptions neighbours;
    MeasurementSpec measurements;
};

// Reads and checks a scene; `overrides` are "key=value" strings (dotted keys) applied on top.
// Refuses unknown keys, wrong types and geometry that makes no sense (fluid outside the tank or in an
// obstacle, spacing larger than a feature), throwing InputError naming the file, line, key and reason.
Scene read_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

// Initial water depth H [m]: the highest fluid surface above the floor.
double initial_depth(const Scene& scene);

}  // namespace surge
