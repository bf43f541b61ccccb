// SPDX-License-Identifier: BSD-3-Clause
// The time loop around a Simulation: measurements every sampling interval, particles, diagnostics, a
// log line and run.json every output interval, guard rails every step, a checkpoint every few output
// intervals, at the end and when the run is asked to stop, and the closing summary.
#pragma once

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "io/checkpoint.hpp"
#include "io/run_record.hpp"
#include "io/vtk_series.hpp"
#include "measure/diagnostics.hpp"
#include "measure/measurement_set.hpp"
#include "measure/neighbour_count.hpp"
#include "solver/instability_report.hpp"
#include "solver/phase_times.hpp"
#include "solver/run_context.hpp"
#include "solver/run_options.hpp"
#include "solver/verlet_lists.hpp"
#include "solver/snapshot_of.hpp"

namespace surge {

// The Verlet lists of a run that has them (null for the cell search and the device pipeline).
template <class Sim>
auto verlet_lists_of(const Sim& sim) {
    if constexpr (requires { sim.verlet_lists(); }) return sim.verlet_lists();
    else return static_cast<const VerletLists<Sim::Dim>*>(nullptr);
}

template <class Sim>
class RunLoop {
public:
    static constexpr int Dim = Sim::Dim;

    // With `resume` (the checkpoint's body, the solver's part already read), the loop continues the
    // run in opts.output: its files are kept up to the checkpoint and appended to.
    RunLoop(Sim& sim, const Scene& scene, const RunOptions& opts, const RunContext<Dim>& ctx, ArchiveReader* resume = nullptr)
        : sim_(sim), scene_(scene), opts_(opts), ctx_(ctx), progress_(start(resume, sim)),
          particles_(opts.output / "particles", "particles",
                     resume ? std::optional(progress_.snapshot_times) : std::nullopt),
          measurements_(scene, sim, opts.output, resume ? &progress_.measurements : nullptr),
          diagnostics_csv_(opts.output / "measurements" / "diagnostics.csv",
                           {"mass [kg]", "kinetic_energy [J]", "potential_energy [J]", "elastic_energy [J]", "particles_lost [-]",
                            "max_density_error [-]", "max_speed [m/s]"},
                           resume ? std::optional(progress_.diagnostics_bytes) : std::nullopt) {
        if (resume) std::filesystem::remove(opts.output / "particles" / "last_state.vtp");
    }

    RunSummary run() {
        const auto t0 = std::chrono::steady_clock::now();
        auto wall = [&] { return progress_.wall_s + seconds_since(t0); };
        const double end = scene_.end_time;
        write_run_record(opts_.output / "run.json", record(wall(), "running", ""));
        try {
            for (;;) {
                sim_.refresh();
                {
                    const auto timed = sim_.phase_times().time(Phase::measurements);
                    measurements_.sample(sim_);
                }
                const bool done = sim_.time() >= end - 1e-12;
                if (done || sim_.time() >= progress_.next_output - 1e-12) {
                    const auto timed = sim_.phase_times().time(Phase::output);
                    output(wall());
                    progress_.next_output += scene_.output_interval;
                    ++progress_.outputs;
                    checkpoint_due_ = opts_.checkpoint_every > 0 && progress_.outputs % opts_.checkpoint_every == 0;
                    if (!done) write_run_record(opts_.output / "run.json", record(wall(), "running", ""));
                }
                if (done) break;
                const double dt = sim_.step();
                {
                    const auto timed = sim_.phase_times().time(Phase::guards);
                    guard_step(dt);
                    check_particles();
                }
                // The checkpoint holds the state between a step and the next sample, so a run continued
                // from it samples and writes exactly what this one would have.
                const int signal = opts_.stop_signal ? opts_.stop_signal() : 0;
                if (signal || checkpoint_due_ || sim_.time() >= end - 1e-12) {
                    const auto timed = sim_.phase_times().time(Phase::output);
                    checkpoint(wall());
                }
                if (signal) interrupt(signal, wall());
            }
        } catch (const InstabilityError& e) {
            finish(wall(), "unstable", e.what());
            throw;
        }
        return finish(wall(), "completed", "");
    }

private:
    static LoopProgress start(ArchiveReader* resume, const Sim& sim) {
        LoopProgress p;
        p.initial_particles = sim.fluid().size();
        if (resume) {
            (*resume)(p);
            ++p.segments;
        }
        return p;
    }

    static double seconds_since(std::chrono::steady_clock::time_point t0) {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }

    void output(double wall) {
        const Diagnostics d = diagnostics(sim_.fluid(), ctx_.diagnostics);
        if (!progress_.initial_energy) progress_.initial_energy = total_energy(d);
        diagnostics_csv_.row(sim_.time(), {d.mass, d.kinetic_energy, d.potential_energy, d.elastic_energy,
                                           static_cast<double>(progress_.lost), d.max_density_error, d.max_speed});
        diagnostics_csv_.flush();
        measurements_.flush();
        if (opts_.write_particles) particles_.write(snapshot_of(sim_));
        log_line(d, wall);
    }

    void checkpoint(double wall) {
        LoopProgress p = progress_;
        p.wall_s = wall;
        p.measurements = measurements_.marks();
        p.diagnostics_bytes = diagnostics_csv_.bytes();
        p.snapshot_times = particles_.times();
        ArchiveWriter w;
        sim_.archive(w);
        w(p);
        write_checkpoint(opts_.output, ctx_.identity, sim_.time(), sim_.steps(), w.bytes);
        checkpoint_time_ = sim_.time();
        checkpoint_due_ = false;
    }

    // After the checkpoint: the last state for ParaView, run.json, and the message the command line prints.
    [[noreturn]] void interrupt(int signal, double wall) {
        if (opts_.write_particles) particles_.write_single(snapshot_of(sim_), "last_state.vtp");
        std::ostringstream s;
        s << "interrupted by " << signal_name(signal) << " at t = " << sim_.time() << " s, step " << sim_.steps();
        finish(wall, "interrupted", s.str());
        s << "; checkpoint written. Continue with: surge run " << scene_.file.string() << " --output "
          << opts_.output.string() << " --resume (and the same --set options)";
        throw Interrupted(s.str(), signal);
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
          << "; likely cause: " << cause << worst_particles(sim_)
          << energy_history(sim_.fluid(), ctx_.diagnostics, progress_.initial_energy);
        if (opts_.write_particles) particles_.write(snapshot_of(sim_));
        throw InstabilityError(s.str());
    }

    ParticleGuard<Dim> guard() const {
        return {ctx_.tank, ctx_.escape, ctx_.obstacles.data(), static_cast<int>(ctx_.obstacles.size()),
                ctx_.diagnostics.rho0(), ctx_.density_band, ctx_.max_speed};
    }

    // Stops on a particle through a wall, with a density outside the band or faster than c0; removes
    // splashes that left an open tank, and says so. A parallel pass first asks whether any particle needs it; nearly
    // every step none does, and the serial pass that names them is skipped.
    void check_particles() {
        const ParticleGuard<Dim> g = guard();
        if (sim_.count_flagged(g) == 0) return;
        const auto& f = sim_.fluid();
        std::vector<char> keep(f.size(), 1);
        long escaped = 0, crossed = 0, dense = 0, fast = 0;
        std::ostringstream where, density, speed;
        where.precision(4);
        density.precision(4);
        speed.precision(4);
        for (Index i = 0; i < f.size(); ++i) {
            if (g.out_of_band(f.rho[i]) && dense++ < 5)
                density << "\n    particle id " << f.id[i] << " at (" << f.x[i].transpose() << ") m, rho = " << f.rho[i]
                        << " kg/m^3";
            if (g.too_fast(f.v[i]) && fast++ < 5)
                speed << "\n    particle id " << f.id[i] << " at (" << f.x[i].transpose() << ") m, |v| = " << f.v[i].norm()
                      << " m/s, rho = " << f.rho[i] << " kg/m^3" << fluid_neighbourhood(sim_.physics(), f, i);
            const Whereabouts w = g.where_is(f.x[i]);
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
        if (fast > 0) {
            std::ostringstream mach;
            mach << fast << " particles move faster than the sound speed c0 = " << ctx_.max_speed << " m/s:" << speed.str();
            stop(mach.str(), "a flow faster than its sound speed (c0 too low for the surge), or a particle driven without "
                             "bound: in a clump (pairing or tensile instability) an XSPH weight above 1 moves it against "
                             "its own velocity, so a wall force or the pressure accelerates it while it stays put (see "
                             "each particle's XSPH weight)");
        }
        if (escaped > 0) {
            sim_.remove_particles(keep);
            progress_.lost += escaped;
            if (opts_.log)
                *opts_.log << "  t = " << sim_.time() << " s: " << escaped
                           << " particles left over the tank walls and were removed (" << progress_.lost << " so far)\n";
        }
    }

    RunRecord record(double wall, const std::string& status, const std::string& reason) const {
        RunRecord rec;
        rec.scene = scene_.name;
        rec.engine_version = ctx_.engine_version;
        rec.resolution_m = scene_.particle_spacing;
        rec.particles = progress_.initial_particles;
        rec.particles_lost = progress_.lost;
        rec.steps = sim_.steps();
        rec.end_time_s = sim_.time();
        rec.wall_s = wall;
        rec.particle_steps_per_s = wall > 0 ? sim_.fluid().size() * double(rec.steps) / wall : 0;
        rec.threads = omp_get_max_threads();
        rec.device = name_of(opts_.device);
        rec.precision = name_of(opts_.precision);
        rec.peak_memory_kb = peak_memory_kb();
        if (const auto* lists = verlet_lists_of(sim_)) rec.neighbour_list_builds = lists->builds() - first_builds_;
        rec.status = status;
        rec.stop_reason = reason;
        rec.segments = progress_.segments;
        rec.checkpoint_time_s = checkpoint_time_;
        rec.pid = static_cast<long>(getpid());
        rec.host = this_host();
        rec.measurements = measurements_.files();
        rec.measurements.push_back("measurements/diagnostics.csv");
        return rec;
    }

    RunSummary finish(double wall, const std::string& status, const std::string& reason) {
        measurements_.flush();
        diagnostics_csv_.flush();
        const RunRecord rec = record(wall, status, reason);
        write_run_record(opts_.output / "run.json", rec);
        RunSummary r;
        r.wall_s = wall;
        r.steps = rec.steps;
        r.particles = sim_.fluid().size();
        r.particle_steps_per_s = rec.particle_steps_per_s;
        r.peak_memory_kb = rec.peak_memory_kb;
        r.threads = rec.threads;
        if (opts_.log) {
            char b[256];
            std::snprintf(b, sizeof b,
                          "%s: wall time %s (%.2f s), %ld steps, %ld particles, %.3g particle-steps/s, "
                          "%d threads, peak memory %.1f MB (10^6 B)\n",
                          status == "completed" ? "done" : status.c_str(), duration(wall).c_str(), wall, r.steps,
                          r.particles, r.particle_steps_per_s, r.threads, r.peak_memory_kb * 1024.0 / 1e6);
            *opts_.log << b << std::flush;
            if (opts_.profile) {
                sim_.phase_times().print(*opts_.log, wall - progress_.wall_s, r.steps - first_step_);
                sim_.refresh();  // the sources of the final state (a no-op when the last step left them fresh)
                if constexpr (requires { sim_.ensure_sources(); }) sim_.ensure_sources();
                const NeighbourCount nb = count_neighbours(sim_.fluid(), sim_.sources(), sim_.source_cells(),
                                                           sim_.physics().kernel.support_radius());
                std::snprintf(b, sizeof b,
                              "neighbours per fluid particle at the end (itself included, within 2h): %.2f, of them fluid %.2f\n",
                              nb.mean, nb.mean_fluid);
                *opts_.log << b << std::flush;
                if (const auto* lists = verlet_lists_of(sim_)) {
                    const long steps = r.steps - first_step_, builds = lists->builds() - first_builds_;
                    const NeighbourList<Dim>& list = lists->list();
                    std::snprintf(b, sizeof b,
                                  "Verlet lists: built %ld times in %ld steps (every %.1f steps), skin %.3g m, "
                                  "%.1f entries per row, %.1f MB\n",
                                  builds, steps, builds ? double(steps) / builds : 0.0, lists->skin(),
                                  list.rows() ? double(list.size()) / list.rows() : 0.0, list.bytes() / 1e6);
                    *opts_.log << b << std::flush;
                }
            }
        }
        return r;
    }

    Sim& sim_;
    const Scene& scene_;
    const RunOptions& opts_;
    const RunContext<Dim>& ctx_;
    LoopProgress progress_;  // first: the files below are opened at its marks when resuming
    VtkSeries particles_;
    MeasurementSet<Sim> measurements_;
    CsvSeries diagnostics_csv_;
    bool checkpoint_due_ = false;
    std::optional<double> checkpoint_time_;
    long first_step_ = sim_.steps();  // of this segment
    long first_builds_ = verlet_lists_of(sim_) ? verlet_lists_of(sim_)->builds() : 0;  // of this segment
};

}  // namespace surge
