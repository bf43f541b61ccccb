// SPDX-License-Identifier: BSD-3-Clause
// Particle, cell and memory estimates from the scene alone (no lattice is built).
#include "solver/resource_check.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "interactions/pair.hpp"
#include "neighbours/cell_grid.hpp"

namespace surge {

namespace {

// Resident bytes, fitted to the peak memory of runs of the default 2D scene (0.4 and 0.2 mm) and
// tall_column_3d (10 and 7.5 mm), particle files written (bench/README.md, "Memory"). A fluid particle
// carries its state and half-step copy, its source-block slot, two rate sets and its cell-list
// entries; a wall-surface particle its Type I or dummy particles and ghosts; a cell the starts and
// fill counters of three cell lists (Index, 4 B each).
constexpr double bytes_per_particle_2d = 560;
constexpr double bytes_per_particle_3d = 540;
constexpr double bytes_per_surface_particle = 400;  // per dx^(D-1) of wall surface
constexpr double bytes_per_cell = 24;
constexpr double fixed_bytes = 20e6;  // the program and its libraries (VTK, OpenMP runtime)

std::string gigabytes(double b) {
    char s[32];
    std::snprintf(s, sizeof s, "%.3g GB", b / 1e9);
    return s;
}

}  // namespace

ResourceEstimate estimate_resources(const Scene& s) {
    const int d = s.dimensions;
    const double dx = s.particle_spacing;
    const double h = s.physics.smoothing_length_ratio * dx;
    ResourceEstimate e;
    for (const FluidBlock& b : s.fluid) {
        if (b.needs_spacing && dx > *b.needs_spacing) continue;
        double n = 1;
        for (int a = 0; a < d; ++a) n *= std::max(1.0, std::floor((b.hi[a] - b.lo[a]) / dx + 1e-9));
        e.fluid_particles += n;
    }
    // Wall surface of the tank and the obstacles, in particles of one layer.
    auto surface = [&](const Point& lo, const Point& hi) {
        double total = 0;
        for (int a = 0; a < d; ++a) {
            double face = 1;
            for (int b = 0; b < d; ++b)
                if (b != a) face *= hi[b] - lo[b];
            total += 2 * face;
        }
        return total;
    };
    double area = surface(Point{}, s.tank_size);
    for (const Obstacle& o : s.obstacles) area += surface(o.lo, o.hi);
    e.boundary_particles = area / std::pow(dx, d - 1);
    // The grid of initial_state.cpp: the tank, a support and a spacing around it, a tank height of
    // splash room above an open top.
    const double margin = 2 * h + dx;
    e.cells = 1;
    for (int a = 0; a < d; ++a) {
        double L = s.tank_size[a] + 2 * margin;
        if (a == d - 1 && s.open_top) L += s.tank_size[a];
        e.cells *= std::ceil(L / h);
    }
    const double per_particle = d == 2 ? bytes_per_particle_2d : bytes_per_particle_3d;
    e.bytes = fixed_bytes + per_particle * e.fluid_particles + bytes_per_surface_particle * e.boundary_particles +
              bytes_per_cell * e.cells;
    // Pairs evaluated once: each chunk of rows sums into rates of its own for the particles its rows reach
    // (solver/pairwise_rates.hpp). Over the cells, one chunk a thread reaching to the last particle: at most
    // every particle a thread. Over the lists, four chunks a thread, whose windows are their own rows and
    // the column (2D) or layer (3D) of cells past them: less than that at the particle counts runs use.
    if (s.neighbours.pair_evaluation == PairEvaluation::once)
        e.bytes += e.fluid_particles * omp_get_max_threads() * double(d == 2 ? sizeof(FluidRates<2>) : sizeof(FluidRates<3>));
    // Verlet lists (solver/verlet_lists.hpp): a row of the lattice's neighbours within 2h + skin and its
    // copy in the build's per-thread buffers (grown by doubling: up to twice the entries), its start and
    // reach, the positions of the build, and the slot of the second source block (fluid first).
    if (s.neighbours.search == NeighbourSearch::verlet_lists) {
        const double r = 2 * h * (1 + s.neighbours.skin) / dx;  // in spacings
        const double entries = d == 2 ? M_PI * r * r : 4.0 / 3.0 * M_PI * r * r * r;
        const double slot = (2 * d + 4) * sizeof(Real) + sizeof(surge::Index);
        e.bytes += e.fluid_particles * ((3 * entries + 2) * sizeof(surge::Index) + d * sizeof(Real) + slot);
    }
    return e;
}

double available_memory_bytes() {
    double avail = std::numeric_limits<double>::infinity();
    std::ifstream meminfo("/proc/meminfo");
    std::string key;
    double kb = 0;
    std::string unit;
    while (meminfo >> key >> kb >> unit)
        if (key == "MemAvailable:") avail = kb * 1024;
    std::ifstream limit("/sys/fs/cgroup/memory.max"), used("/sys/fs/cgroup/memory.current");
    double max = 0, current = 0;
    if (limit >> max && used >> current) avail = std::min(avail, max - current);  // "max" (no limit) fails to read
    return avail;
}

ResourceEstimate check_resources(const Scene& s, bool force) {
    const ResourceEstimate e = estimate_resources(s);
    char what[200];
    std::snprintf(what, sizeof what, "%.3g fluid particles, %.3g wall-surface particles and %.3g grid cells", e.fluid_particles,
                  e.boundary_particles, e.cells);
    char dx[64];
    std::snprintf(dx, sizeof dx, "%g", s.particle_spacing);
    const std::string at = s.file.string() + ": particle_spacing = " + dx + " m makes about " + what;
    constexpr double index_limit = std::numeric_limits<std::int32_t>::max();
    if (e.fluid_particles + e.boundary_particles > index_limit || e.cells > index_limit)
        throw InputError(at + ", beyond the engine's 32-bit particle and cell indices (2^31 - 1); choose a coarser spacing");
    const double avail = available_memory_bytes();
    if (!force && e.bytes > avail)
        throw InputError(at + ", an estimated " + gigabytes(e.bytes) + " of memory, more than the " + gigabytes(avail) +
                         " this machine has available; choose a coarser spacing, or pass --force to run anyway");
    return e;
}

}  // namespace surge
