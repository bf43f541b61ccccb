// SPDX-License-Identifier: BSD-3-Clause
// Wall time spent in each phase of the time loop (`surge run --profile` prints it): where a step's
// time goes, so a speed change can say what it predicted and measure what it got (bench/README.md).
#pragma once

#include <omp.h>

#include <array>
#include <cstdio>
#include <ostream>

namespace surge {

enum class Phase { ghosts, sources, wall_pressure, pairs, integrate, sort, lists, filter, shifting, measurements, output, guards, count };

struct PhaseTimes {
    std::array<double, static_cast<int>(Phase::count)> seconds{};

    // Adds the time from its construction to its destruction to one phase.
    struct Scope {
        PhaseTimes& times;
        Phase phase;
        double start = omp_get_wtime();
        ~Scope() { times.seconds[static_cast<int>(phase)] += omp_get_wtime() - start; }
    };
    Scope time(Phase p) { return Scope{*this, p}; }

    static const char* name(int k) {
        static const char* names[] = {"ghosts (Type II)", "source block: cell list + copy",
                                      "  of which wall pressure (Adami)", "pair passes", "kick and drift", "fluid sort (cell order)",
                                      "neighbour lists (sort + build)",
                                      "density filter", "particle shifting", "measurements", "output (particles, CSV)", "guard rails"};
        return names[k];
    }

    void print(std::ostream& out, double wall, long steps) const {
        double sum = 0;  // the wall pressure is timed inside the source block
        for (int k = 0; k < static_cast<int>(Phase::count); ++k)
            if (k != static_cast<int>(Phase::wall_pressure)) sum += seconds[k];
        char b[160];
        out << "profile (wall time per phase):\n";
        for (int k = 0; k < static_cast<int>(Phase::count); ++k) {
            if (seconds[k] == 0) continue;
            std::snprintf(b, sizeof b, "  %-32s %9.3f s  %5.1f %%  %8.2f us/step\n", name(k), seconds[k],
                          100 * seconds[k] / wall, steps ? 1e6 * seconds[k] / steps : 0.0);
            out << b;
        }
        std::snprintf(b, sizeof b, "  %-32s %9.3f s  %5.1f %%\n", "other", wall - sum, 100 * (wall - sum) / wall);
        out << b;
    }
};

}  // namespace surge
