// SPDX-License-Identifier: BSD-3-Clause
// The time loop around a Simulation: measurements every sampling interval, particles, diagnostics and
// a log line every output interval, guard rails every step, and the closing summary and run.json.
#pragma once

#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "io/run_record.hpp"
#include "io/vtk_series.hpp"
#include "measure/diagnostics.hpp"
#include "measure/measurement_set.hpp"
#include "solver/escape_check.hpp"
#include "solver/phase_times.hpp"
#include "solver/run_options.hpp"
#include "solver/snapshot_of.hpp"

namespace surge {

template <int Dim>
struct RunContext {
    Box<Dim> tank;
    std::vector<Box<Dim>> obstacles;
    DiagnosticsParams diagnostics;
    EscapeParams escape;
    double density_band;        // [-] a density outside (1 -/+ band) rho0 means the run has broken
    double min_dt;              // [s] a step below this means the run has collapsed
    std::string engine_version;
};

inline long peak_memory_kb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss;
}

inline std::string duration(double s) {
    char b[32];
    if (s < 120) std::snprintf(b, sizeof b, "%.0f s", s);
    else if (s < 7200) std::snprintf(b, sizeof b, "%.1f min", s / 60);
    else std::snprintf(b, sizeof b, "%.1f h", s / 3600);
    return b;
}

template <class Sim>
class RunLoop {
public:
    static constexpr int Dim = Sim::Dim;

    RunLoop(Sim& sim, const Scene& scene, const RunOptions& opts, const RunContext<Dim>& ctx)
        : sim_(sim), scene_(scene), opts_(opts), ctx_(ctx),
          particles_(opts.output / "particles", "particles"),
          measurements_(scene, sim, opts.output),
          diagnostics_csv_(opts.output / "measurements" / "diagnostics.csv",
                           {"mass [kg]", "kinetic_energy [J]", "potential_energy [J]", "elastic_energy [J]", "particles_lost [-]",
                            "max_density_error [-]", "max_speed [m/s]"}) {}

    RunSummary run() {
        const auto start = std::chrono::steady_clock::now();
        double next_output = 0;
        const double end = scene_.end_time;
        try {
            for (;;) {
                sim_.refresh();
                {
                    const auto timed = sim_.phase_times().time(Phase::measurements);
                    measurements_.sample(sim_);
                }
                const bool done = sim_.time() >= end - 1e-12;
                if (done || sim_.time() >= next_output - 1e-12) {
                    const auto timed = sim_.phase_times().time(Phase::output);
                    output(seconds_since(start));
                    next_output += scene_.output_interval;
                }
                if (done) break;
                const double dt = sim_.step();
                const auto timed = sim_.phase_times().time(Phase::guards);
                guard_step(dt);
                check_particles();
            }
        } catch (const InstabilityError&) {
            finish(seconds_since(start), "stopped: unstable");
            throw;
        }
        return finish(seconds_since(start), "completed");
    }

private:
    static double seconds_since(std::chrono::steady_clock::time_point t0) {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }

    static double total_energy(const Diagnostics& d) {
        return d.kinetic_energy + d.potential_energy + d.elastic_energy;
    }

    void output(double wall) {
        const Diagnostics d = diagnostics(sim_.fluid(), ctx_.diagnostics);
        if (!initial_energy_) initial_energy_ = total_energy(d);
        diagnostics_csv_.row(sim_.time(), {d.mass, d.kinetic_energy, d.potential_energy, d.elastic_energy, static_cast<double>(lost_),
                                           d.max_density_error, d.max_speed});
        diagnostics_csv_.flush();
        measurements_.flush();
        if (opts_.write_particles) particles_.write(snapshot_of(sim_));
        log_line(d, wall);
    }

    void log_line(const Diagnostics& d, double wall) {
        if (!opts_.log) return;
        const double pps = wall > 0 ? sim_.fluid().size() * double(sim_.steps()) / wall : 0;
        const double eta = sim_.time() > 0 ? std::max(0.0, wall * (scene_.end_time - sim_.time()) / sim_.time()) : 0;
        char b[320];
        std::snprintf(b, sizeof b,
                      "t = %8.5f s  dt = %.3e s  steps %7ld  particles %ld  %.3g particle-steps/s  "
                      "mass %.6g kg  E_kin %.4g J  max|v| %.3g m/s  ETA %s\n",
                      sim_.time(), sim_.steps() ? sim_.last_bounds().dt() : 0.0, sim_.steps(),
                      static_cast<long>(sim_.fluid().size()), pps, d.mass, d.kinetic_energy, d.max_speed,
                      duration(eta).c_str());
        *opts_.log << b << std::flush;
    }

    void guard_step(double dt) {
        if (!std::isfinite(dt)) stop("the time step is not finite (NaN or Inf in velocities or accelerations)",
                                     "blow-up: a force term diverged; try a smaller courant number or artificial viscosity");
        if (dt < ctx_.min_dt) {
            std::ostringstream s;
            s << "the time step collapsed to " << dt << " s (floor " << ctx_.min_dt << " s)";
            stop(s.str(), "a huge acceleration (particles clumping or colliding with a wall)");
        }
    }

    [[noreturn]] void stop(const std::string& what, const std::string& cause) {
        std::ostringstream s;
        s << "run stopped at step " << sim_.steps() << ", t = " << sim_.time() << " s: " << what
          << "; likely cause: " << cause << worst_particles() << energy_history();
        if (opts_.write_particles) particles_.write(snapshot_of(sim_));
        throw InstabilityError(s.str());
    }

    // Stops on a particle through a wall or with a density outside the band; removes splashes that
    // left an open tank, and says so.
    void check_particles() {
        const auto& f = sim_.fluid();
        std::vector<char> keep(f.size(), 1);
        long escaped = 0, crossed = 0, dense = 0;
        std::ostringstream where, density;
        where.precision(4);
        density.precision(4);
        const double rho0 = ctx_.diagnostics.rho0();
        for (Index i = 0; i < f.size(); ++i) {
            if (std::abs(f.rho[i] / rho0 - 1.0) > ctx_.density_band && dense++ < 5)
                density << "\n    particle id " << f.id[i] << " at (" << f.x[i].transpose() << ") m, rho = " << f.rho[i]
                        << " kg/m^3";
            Whereabouts w = whereabouts(f.x[i], ctx_.tank, ctx_.escape);
            for (const Box<Dim>& b : ctx_.obstacles)
                if (deep_inside(f.x[i], b, ctx_.escape.tolerance)) w = Whereabouts::through_wall;
            if (w == Whereabouts::inside) continue;
            if (w == Whereabouts::escaped) {
                keep[i] = 0;
                ++escaped;
                continue;
            }
            if (crossed++ < 5)
                where << "\n    particle id " << f.id[i] << " at (" << f.x[i].transpose() << ") m, v = ("
                      << f.v[i].transpose() << ") m/s";
        }
        if (crossed > 0)
            stop(std::to_string(crossed) + " particles went through a wall:" + where.str(),
                 "wall penetration: the time step is too large or the wall force too weak for the impact");
        if (dense > 0) {
            std::ostringstream band;
            band << dense << " particles have a density outside " << 1 - ctx_.density_band << "-" << 1 + ctx_.density_band
                 << " rho0:" << density.str();
            stop(band.str(), "compression beyond weak compressibility (sound speed too low for the impact) or "
                             "tensile clumping (particles pulled together by negative pressure)");
        }
        if (escaped > 0) {
            sim_.remove_particles(keep);
            lost_ += escaped;
            if (opts_.log)
                *opts_.log << "  t = " << sim_.time() << " s: " << escaped
                           << " particles left over the tank walls and were removed (" << lost_ << " so far)\n";
        }
    }

    // How far the total energy has risen above its start: a scheme that gains energy (XSPH, the
    // predictor-corrector without dissipation; stability/README.md) ends in one of the failures above.
    std::string energy_history() const {
        if (!initial_energy_ || *initial_energy_ == 0) return "";
        const double rise = total_energy(diagnostics(sim_.fluid(), ctx_.diagnostics)) / *initial_energy_ - 1.0;
        std::ostringstream s;
        s.precision(3);
        s << "\n  total energy (kinetic + potential + elastic) " << (rise >= 0 ? "+" : "") << 100 * rise
          << " % of its start";
        if (rise > 0.01)
            s << ": the run gained energy before it failed (sources: XSPH, or the predictor-corrector "
                 "without dissipation; stability/README.md)";
        return s.str();
    }

    // The particles with the largest accelerations, where they are and how fast they go.
    std::string worst_particles() {
        sim_.refresh();
        const auto& r = sim_.rates();
        const auto& f = sim_.fluid();
        if (r.size() != static_cast<std::size_t>(f.size())) return "";
        std::vector<Index> idx(f.size());
        for (Index i = 0; i < f.size(); ++i) idx[i] = i;
        const std::size_t k = std::min<std::size_t>(3, idx.size());
        auto accel = [&](Index i) { return r[i].dv_dt.norm(); };
        std::partial_sort(idx.begin(), idx.begin() + k, idx.end(), [&](Index a, Index b) {
            const double aa = accel(a), ab = accel(b);
            return std::isnan(aa) ? !std::isnan(ab) || a < b : aa > ab;
        });
        std::ostringstream s;
        s.precision(4);
        s << "\n  largest accelerations:";
        for (std::size_t n = 0; n < k; ++n) {
            const Index i = idx[n];
            s << "\n    particle id " << f.id[i] << " at (" << f.x[i].transpose() << ") m, |a| = " << accel(i)
              << " m/s^2, |v| = " << f.v[i].norm() << " m/s, rho = " << f.rho[i] << " kg/m^3";
        }
        return s.str();
    }

    RunSummary finish(double wall, const std::string& status) {
        measurements_.flush();
        RunSummary r;
        r.wall_s = wall;
        r.steps = sim_.steps();
        r.particles = sim_.fluid().size();
        r.particle_steps_per_s = wall > 0 ? r.particles * double(r.steps) / wall : 0;
        r.peak_memory_kb = peak_memory_kb();
        r.threads = omp_get_max_threads();
        RunRecord rec;
        rec.scene = scene_.name;
        rec.engine_version = ctx_.engine_version;
        rec.resolution_m = scene_.particle_spacing;
        rec.particles = initial_particles_;
        rec.particles_lost = lost_;
        rec.steps = r.steps;
        rec.end_time_s = sim_.time();
        rec.wall_s = wall;
        rec.particle_steps_per_s = r.particle_steps_per_s;
        rec.threads = r.threads;
        rec.peak_memory_kb = r.peak_memory_kb;
        rec.status = status;
        rec.measurements = measurements_.files();
        rec.measurements.push_back("measurements/diagnostics.csv");
        write_run_record(opts_.output / "run.json", rec);
        if (opts_.log) {
            char b[256];
            std::snprintf(b, sizeof b,
                          "done: wall time %s (%.2f s), %ld steps, %ld particles, %.3g particle-steps/s, "
                          "%d threads, peak memory %.1f MB\n",
                          duration(wall).c_str(), wall, r.steps, r.particles, r.particle_steps_per_s, r.threads,
                          r.peak_memory_kb / 1024.0);
            *opts_.log << b << std::flush;
            if (opts_.profile) sim_.phase_times().print(*opts_.log, wall, r.steps);
        }
        return r;
    }

    Sim& sim_;
    const Scene& scene_;
    const RunOptions& opts_;
    const RunContext<Dim>& ctx_;
    VtkSeries particles_;
    MeasurementSet<Sim> measurements_;
    CsvSeries diagnostics_csv_;
    long lost_ = 0;
    long initial_particles_ = sim_.fluid().size();
    std::optional<double> initial_energy_;
};

}  // namespace surge
