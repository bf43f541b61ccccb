// SPDX-License-Identifier: BSD-3-Clause
// Where a rate pass spends its time, per particle and per pair, on one thread: the engine's own loop
// body (solver/fluid_rates.hpp) over a jittered lattice of fluid in cell order, against its parts.
//
//   search   the cell-list candidates and the r < 2h test, no terms
//   full     fluid_rates<all> (the baseline's terms: continuity, pressure, Lo & Shao, XSPH)
//   density  fluid_rates<density> (the Verlet half state: continuity and XSPH)
//   terms    make_pair and the terms alone, over neighbour lists found beforehand
//   compact  the candidates within 2h first written to a list without a branch, then the terms over it
//   rows     the terms over rows of every candidate within 2h + skin, each tested for r < 2h first (the
//            engine's Verlet-list pass, solver/fluid_rates.hpp)
//
// The lattice is the default scene's fluid block at dx = 1.3 mm in 2D (112 x 224) and tall_column_3d's
// at 12.5 mm in 3D (32 x 32 x 36), h = 1.3 dx, with no walls: what bench/README.md compares with the
// pair passes of `surge run --profile`. Usage: build/bench/surge_pair_cost [repeats]   (default 5)
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "device/device_physics.hpp"
#include "neighbours/cell_list.hpp"
#include "solver/fluid_rates.hpp"

namespace surge {
namespace {

// Every rate a pass computed, so that none of its terms is optimised away: with d rho/dt alone kept, GCC
// dropped the full pass's pressure, viscosity and XSPH terms (they then timed as the density pass).
template <int Dim>
double every_rate(const FluidRates<Dim>& r) {
    return r.dv_dt.sum() + r.drho_dt + r.xsph_dv.sum() + r.wall_stiffness;
}

struct Neighbour {
    Index j;
    Real r2;
};

template <int Dim>
struct Lattice {
    std::vector<Vec<Dim>> x, v;
    std::vector<Real> rho, p, m, p_rho2;
    std::vector<Index> body;
    CellList<Dim> cells, walls;
    std::vector<Vec<Dim>> wall_x;
};

template <int Dim>
Lattice<Dim> lattice(const std::array<int, Dim>& n, Real dx, const Tait& eos) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<Real> u(-1.0, 1.0);
    std::vector<Vec<Dim>> x0;
    int count = 1;
    for (int a = 0; a < Dim; ++a) count *= n[a];
    for (int c = 0; c < count; ++c) {
        Vec<Dim> p;
        for (int a = 0, r = c; a < Dim; r /= n[a], ++a) p[a] = (r % n[a] + 0.5 + 0.05 * u(rng)) * dx;
        x0.push_back(p);
    }
    Lattice<Dim> L;
    Vec<Dim> hi;
    for (int a = 0; a < Dim; ++a) hi[a] = (n[a] + 1) * dx;
    const auto grid = CellGrid<Dim>::covering(Vec<Dim>::Zero(), hi, 2.0 * 1.3 * dx);
    L.cells.build(grid, x0);
    for (Index k : L.cells.order()) {
        L.x.push_back(x0[k]);
        Vec<Dim> v;
        for (int a = 0; a < Dim; ++a) v[a] = 0.5 * u(rng);
        L.v.push_back(v);
        const Real rho = 1000.0 * (1.0 + 0.01 * u(rng));
        L.rho.push_back(rho);
        L.p.push_back(eos.pressure(rho));
        L.p_rho2.push_back(L.p.back() / (rho * rho));
        L.m.push_back(1000.0 * std::pow(dx, Dim));
        L.body.push_back(-1);
    }
    L.cells.build(grid, L.x);  // the sorted copy's own list (identity order)
    L.walls.build(grid, L.wall_x);
    return L;
}

// The fastest of `repeats` timings of f() [s].
template <class F>
double fastest(int repeats, F&& f) {
    double best = 1e300;
    for (int r = 0; r < repeats; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        f();
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    return best;
}

template <int Dim>
void report(const char* name, const std::array<int, Dim>& n, Real dx, int repeats) {
    const Real h = 1.3 * dx;
    const Real eta2 = 0.01 * h * h;
    const Tait eos(TaitParams{1000.0, 24.0, 7.0, 0.95, true});
    Vec<Dim> g = Vec<Dim>::Zero();
    g[Dim - 1] = -9.81;
    const BaselinePhysics<Dim> phys{CubicSpline<Dim>(h), LaminarViscosityLoShao2002{1e-6, eta2}, Off{},
                                    XsphMonaghan1989{0.5, false}, Off{}, eos, LennardJonesWall{0.0, 0.0}, g};
    const Lattice<Dim> L = lattice<Dim>(n, dx, eos);
    const SourceView<Dim> s{L.x.data(), L.v.data(), L.rho.data(), L.p.data(), L.m.data(), L.p_rho2.data(), L.body.data()};
    const Neighbourhood<Dim> nb{s, L.cells.ranges(), L.wall_x.data(), L.walls.ranges()};
    const Index N = static_cast<Index>(L.x.size());
    const Real support2 = phys.kernel.support_radius() * phys.kernel.support_radius();

    long candidates = 0, pairs = 0;
    Index most_candidates = 0;  // of one particle: the compacted list's size
    std::vector<std::vector<Neighbour>> lists(N);
    for (Index i = 0; i < N; ++i) {
        Index mine = 0;
        nb.source_cells.for_each_candidate(L.x[i], [&](Index j) {
            ++mine;
            const Real r2 = (L.x[i] - L.x[j]).squaredNorm();
            if (r2 < support2) lists[i].push_back({j, r2});
        });
        candidates += mine;
        most_candidates = std::max(most_candidates, mine);
    }
    for (const auto& l : lists) pairs += static_cast<long>(l.size());
    // Verlet-list rows as the engine keeps them: every candidate within 2h + skin (skin 0.1 of 2h)
    const Real listed2 = 1.1 * 1.1 * support2;
    std::vector<Index> row_start{0}, listed;
    for (Index i = 0; i < N; ++i) {
        nb.source_cells.for_each_candidate(L.x[i], [&](Index j) {
            if ((L.x[i] - L.x[j]).squaredNorm() < listed2) listed.push_back(j);
        });
        row_start.push_back(static_cast<Index>(listed.size()));
    }

    double sink = 0;
    const double t_search = fastest(repeats, [&] {
        long kept = 0;
        for (Index i = 0; i < N; ++i)
            nb.source_cells.for_each_candidate(L.x[i], [&](Index j) {
                const Vec<Dim> r_ij = L.x[i] - L.x[j];
                if (r_ij.squaredNorm() >= support2) return;
                ++kept;
            });
        sink += kept;
    });
    const auto pass = [&]<RatesOf What> {
        return fastest(repeats, [&] {
            for (Index i = 0; i < N; ++i) sink += every_rate(fluid_rates<BaselinePhysics<Dim>, What>(phys, particle_ref(L.x[i], L.v[i], L.rho[i], L.p[i]), nb));
        });
    };
    const auto terms = [&]<RatesOf What> {
        return fastest(repeats, [&] {
            for (Index i = 0; i < N; ++i) {
                const ParticleRef<Dim> pi = particle_ref(L.x[i], L.v[i], L.rho[i], L.p[i]);
                FluidRates<Dim> acc;
                for (const Neighbour& q : lists[i]) add_pair<What>(phys, acc, make_pair(phys, pi, s, q.j, Vec<Dim>(pi.x - L.x[q.j]), q.r2));
                sink += every_rate(acc);
            }
        });
    };
    const auto compacted = [&]<RatesOf What> {
        return fastest(repeats, [&] {
            std::vector<Index> near(most_candidates);
            for (Index i = 0; i < N; ++i) {
                const ParticleRef<Dim> pi = particle_ref(L.x[i], L.v[i], L.rho[i], L.p[i]);
                int k = 0;
                nb.source_cells.for_each_candidate(pi.x, [&](Index j) {
                    near[k] = j;
                    k += (pi.x - L.x[j]).squaredNorm() < support2;
                });
                FluidRates<Dim> acc;
                for (int c = 0; c < k; ++c) {
                    const Vec<Dim> r_ij = pi.x - L.x[near[c]];
                    add_pair<What>(phys, acc, make_pair(phys, pi, s, near[c], r_ij, r_ij.squaredNorm()));
                }
                sink += every_rate(acc);
            }
        });
    };
    const double t_rows = fastest(repeats, [&] {
        for (Index i = 0; i < N; ++i) {
            const ParticleRef<Dim> pi = particle_ref(L.x[i], L.v[i], L.rho[i], L.p[i]);
            FluidRates<Dim> acc;
            for (Index e = row_start[i]; e < row_start[i + 1]; ++e) add_source<RatesOf::all>(phys, pi, s, listed[e], support2, acc);
            sink += every_rate(acc);
        }
    });
    const double t_compact_full = compacted.template operator()<RatesOf::all>();
    const double t_compact_density = compacted.template operator()<RatesOf::density>();
    const double t_full = pass.template operator()<RatesOf::all>();
    const double t_density = pass.template operator()<RatesOf::density>();
    const double t_terms_full = terms.template operator()<RatesOf::all>();
    const double t_terms_density = terms.template operator()<RatesOf::density>();

    const double per_i = 1e9 / N, per_pair = 1e9 / static_cast<double>(pairs);
    std::printf("%s: %d particles, %.1f candidates and %.1f neighbours (r < 2h, itself included) per particle\n", name, N,
                double(candidates) / N, double(pairs) / N);
    const auto row = [&](const char* what, double t) {
        std::printf("  %-34s %8.1f ns/particle %7.2f ns/pair\n", what, t * per_i, t * per_pair);
    };
    row("search (candidates, r < 2h test)", t_search);
    row("full pass (fluid_rates<all>)", t_full);
    row("density pass (fluid_rates<density>)", t_density);
    row("terms alone, full", t_terms_full);
    row("terms alone, density", t_terms_density);
    row("compacted, full", t_compact_full);
    row("compacted, density", t_compact_density);
    std::printf("  Verlet-list rows, skin 0.1 of 2h: %.1f entries per particle\n", double(listed.size()) / N);
    row("rows, r < 2h tested, full", t_rows);
    volatile double kept = sink;  // the loops' results are used, so none of them is optimised away
    (void)kept;
}

}  // namespace
}  // namespace surge

int main(int argc, char** argv) {
    char* end = nullptr;
    const long repeats = argc > 1 ? std::strtol(argv[1], &end, 10) : 5;
    if (argc > 2 || repeats < 1 || repeats > 1000 || (argc > 1 && *end != '\0')) {
        std::fprintf(stderr, "usage: surge_pair_cost [REPEATS]: REPEATS a whole number from 1 to 1000 (default 5)\n");
        return 2;
    }
    omp_set_num_threads(1);
    const int r = static_cast<int>(repeats);
    std::printf("one thread, fastest of %d repeats\n", r);
    surge::report<2>("2D, default scene's block at dx = 1.3 mm", {112, 224}, 0.0013, r);
    surge::report<3>("3D, tall_column_3d's block at dx = 12.5 mm", {32, 32, 36}, 0.0125, r);
    return 0;
}
