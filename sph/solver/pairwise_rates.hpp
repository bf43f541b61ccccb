// SPDX-License-Identifier: BSD-3-Clause
// A rate pass with each fluid pair evaluated once ([neighbours] pair_evaluation = "once"):
//
//   for every fluid pair (i, j) within the support, i < j:
//     r_ij, |r_ij|, W_ij and grad_i W_ij once (make_pair),
//     rates_i += terms(q),  rates_j += terms(swapped(q))        (interactions/pair.hpp)
//   a ghost or wall-dummy neighbour acts on i alone, as in the per-particle pass (solver/fluid_rates.hpp).
//
// The terms are Physics::pair and ::density_pair, evaluated for both sides at once in the two lanes of
// Double2 (solver/pair_both_sides.hpp), so every contribution is bit for bit the per-particle pass's: only
// the order of the sums differs. What is saved is the pair's geometry, kernel and gradient on the second
// side, and half the instructions of the terms, the divisions included (bench/README.md).
// The rows are split into chunks, contiguous ranges of particles: over Verlet lists four a thread with
// equal numbers of listed pairs (the rows' lengths differ along the cell order: fewer neighbours at the
// free surface and the walls), over the cells one a thread with equal counts. Each thread runs its own
// chunks, then takes those left in the other threads' queues, so a thread slowed by the machine holds
// the others up for one chunk, not for half the pass. Each chunk sums into rates of its own (the j side
// may belong to another chunk's particles), over only the particles its rows can reach, from its first
// row up to the largest j they list (over the cells: up to the last particle), and the chunks' sums are
// added up in chunk order: the results are the same on the same thread count whichever thread ran a
// chunk, and differ by round-off between counts (bench/README.md).
#pragma once

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <vector>

#include "solver/fluid_rates.hpp"
#include "solver/pair_both_sides.hpp"
#include "solver/pair_run.hpp"

namespace surge {

// The first particle of chunk c's range when rows row_start[0 .. n] are split into `chunks` contiguous
// ranges of equal numbers of entries: the first row that starts at or after c / chunks of them
// (0 for c = 0; a range can be empty, and holds at most one row more than its share).
inline Index equal_pairs_start(const Index* row_start, Index n, int c, int chunks) {
    const long long share = static_cast<long long>(row_start[n]) * c / chunks;
    return static_cast<Index>(std::lower_bound(row_start, row_start + n, share) - row_start);
}

// One chunk's partial rates of particles [first, end), particle j's at data[j - first].
template <int Dim>
struct RatesWindow {
    FluidRates<Dim>* data = nullptr;
    Index first = 0, end = 0;

    bool covers(Index j) const { return j >= first && j < end; }
    FluidRates<Dim>& operator[](Index j) const { return data[j - first]; }
};

template <class PhysicsT>
class PairwiseRates {
public:
    static constexpr int Dim = PhysicsT::dim;

    // rates of every particle of f; origin[k]: the particle source slot k was copied from (fluid: < f.size()).
    // Each pass's loop body is flattened (everything it calls inlined), so that the lanes of the two sides
    // stay in registers (solver/pair_both_sides.hpp).
    template <RatesOf What>
    void evaluate(const PhysicsT& phys, const FluidParticles<Dim>& f, const Neighbourhood<Dim>& nb,
                  const std::vector<Index>& origin, std::vector<FluidRates<Dim>>& rates) {
        const Index n = f.size();
        const Real support2 = phys.kernel.support_radius() * phys.kernel.support_radius();
        const auto to_the_last = [&](Index) { return n; };  // a row's partners: anywhere after it in the cells around
        run<What>(phys, f, nb, rates, 1, equal_counts, to_the_last, [&](Index i, const ParticleRef<Dim>& pi, Real m_i, const FluidRates<Dim>& acc_in, auto& mine) __attribute__((flatten)) {
            FluidRates<Dim> acc = acc_in;  // a local copy: GCC need not assume that the stores to mine[j] change it
            nb.source_cells.for_each_candidate(pi.x, [&](Index k) {
                const Index j = origin[k];
                const bool fluid = j < n;
                if (fluid && j <= i) return;  // the pair is i's partner's; the self pair adds nothing
                const Vec<Dim> r_ij = pi.x - nb.sources.x[k];
                const Real r2 = r_ij.squaredNorm();
                if (r2 >= support2) return;
                const Pair<Dim> q = make_pair(phys, pi, nb.sources, k, r_ij, r2);
                if (fluid) add_pair_both_sides<What>(phys, acc, mine[j], q, m_i);
                else add_pair<What>(phys, acc, q);
            });
            return acc;
        });
    }

    // The same over Verlet lists whose rows hold j > i only (solver/verlet_lists.hpp); the ghosts and
    // dummies near i act on i alone.
    template <RatesOf What>
    void evaluate(const PhysicsT& phys, const FluidParticles<Dim>& f, const ListedNeighbourhood<Dim>& nb,
                  std::vector<FluidRates<Dim>>& rates) {
        const Real support2 = phys.kernel.support_radius() * phys.kernel.support_radius();
        const auto equal_pairs = [&](Index n, int c, int chunks) { return equal_pairs_start(nb.row_start, n, c, chunks); };
        const auto listed_reach = [&](Index end) { return nb.row_reach[end - 1]; };
        run<What>(phys, f, nb, rates, listed_chunks_per_thread, equal_pairs, listed_reach, [&](Index i, const ParticleRef<Dim>& pi, Real m_i, const FluidRates<Dim>& acc_in, auto& mine) __attribute__((flatten)) {
            // The row's sums in a local of their own: the ghost and dummy search below takes acc's address,
            // which kept it in memory through the row, a store and a reload per pair.
            FluidRates<Dim> row = acc_in;
            PairRun<Dim> near(support2);
            const auto fluid_pair = [&](Index j, const Vec<Dim>& r_ij, Real r2, const KernelAt<Real>& k) {
                add_pair_both_sides<What>(phys, row, mine[j], make_pair(phys, pi, source_of(nb.fluid, j), r_ij, r2, k), m_i);
            };
            for (Index e = nb.row_start[i]; e < nb.row_start[i + 1]; ++e) {
                const Index j = nb.neighbours[e];
                const Vec<Dim> r_ij = pi.x - nb.fluid.x[j];
                near.offer(phys, j, r_ij, r_ij.squaredNorm(), fluid_pair);
            }
            near.flush(phys, fluid_pair);
            FluidRates<Dim> acc = row;
            if (nb.near_walls[i]) {
                const auto boundary_pair = [&](Index k, const Vec<Dim>& r_ij, Real r2, const KernelAt<Real>& kernel) {
                    add_pair<What>(phys, acc, make_pair(phys, pi, source_of(nb.boundary, k), r_ij, r2, kernel));
                };
                nb.boundary_cells.for_each_candidate(pi.x, [&](Index k) {
                    const Vec<Dim> r_ij = pi.x - nb.boundary.x[k];
                    near.offer(phys, k, r_ij, r_ij.squaredNorm(), boundary_pair);
                });
                near.flush(phys, boundary_pair);
            }
            return acc;
        });
    }

private:
    static bool near_walls(const Neighbourhood<Dim>&, Index) { return true; }
    static bool near_walls(const ListedNeighbourhood<Dim>& nb, Index i) { return nb.near_walls[i]; }

    // The first particle of chunk c's range when the n particles are split into equal counts.
    static Index equal_counts(Index n, int c, int chunks) {
        const Index size = n / chunks, extra = n % chunks;
        return c * size + std::min<Index>(c, extra);
    }

    // Rows begin .. end - 1, each what this chunk's partners j < i gave i already plus i's own pairs.
    // Flattened, so that the row's body is inlined into the loop: called once a row, it returned its sums
    // through memory (bench/README.md).
    template <class Pairs>
    __attribute__((flatten)) static void rows(const FluidParticles<Dim>& f, Index begin, Index end, const RatesWindow<Dim>& mine,
                                              Pairs& pairs) {
        for (Index i = begin; i < end; ++i) mine[i] = pairs(i, particle_ref(f, i), f.m[i], mine[i], mine);
    }

    // Over the lists, four chunks a thread: a thread slowed by the machine then costs the others about a
    // quarter of its share, and the windows' overlaps (each reaches about a column of cells past its
    // chunk in 2D, a layer in 3D) add little to the zeroing and the adding up. Over the cells a window
    // reaches the last particle, so more chunks would mean more rates to zero: one a thread.
    static constexpr int listed_chunks_per_thread = 4;

    // pairs(i, p_i, m_i, acc, mine) returns acc plus i's pairs, and adds their j sides to the chunk's `mine`;
    // then each chunk's sums of its own range are added up in chunk order, with the walls and gravity, by
    // the thread that ran its rows. first(n, c, chunks): where chunk c's range of particles begins;
    // reach(end): one past the largest j that rows before `end` pair with.
    // Thread t's chunks are t * per_thread .. (t + 1) * per_thread - 1, taken in order; a thread that has
    // run its own takes the next of the other threads' queues, so on a quiet machine every chunk stays on
    // its thread (and its cache lines on its core), pass after pass. The sums do not depend on which thread
    // ran a chunk: the same bits on the same thread count, round-off between counts.
    template <RatesOf What, class NB, class First, class Reach, class Pairs>
    void run(const PhysicsT& phys, const FluidParticles<Dim>& f, const NB& nb, std::vector<FluidRates<Dim>>& rates,
             int per_thread, First&& first, Reach&& reach, Pairs&& pairs) {
        const Index n = f.size();
        const int threads = omp_get_max_threads();
        const int chunks = threads == 1 ? 1 : threads * per_thread;
        const int queue_length = chunks / threads;
        if (partial_.size() < static_cast<std::size_t>(chunks)) partial_.resize(chunks);
        windows_.resize(chunks);
        ends_.resize(chunks);
        ran_by_.resize(chunks);
        if (next_.size() != static_cast<std::size_t>(threads)) next_ = std::vector<std::atomic<int>>(threads);
        for (std::atomic<int>& q : next_) q.store(0, std::memory_order_relaxed);
        rates.resize(n);
#pragma omp parallel num_threads(threads)
        {
            const int me = omp_get_thread_num();
            for (int k = 0; k < threads; ++k) {
                const int queue = (me + k) % threads;
                for (int c; (c = next_[queue].fetch_add(1, std::memory_order_relaxed)) < queue_length;) {
                    c += queue * queue_length;
                    const Index begin = first(n, c, chunks), end = c + 1 == chunks ? n : first(n, c + 1, chunks);
                    const Index window_end = begin == end ? end : std::max(end, reach(end));
                    std::vector<FluidRates<Dim>>& mine = partial_[c];
                    if (mine.size() < static_cast<std::size_t>(window_end - begin)) mine.resize(window_end - begin);
                    std::fill_n(mine.begin(), window_end - begin, FluidRates<Dim>{});
                    windows_[c] = {mine.data(), begin, window_end};
                    ends_[c] = end;
                    ran_by_[c] = me;
                    rows(f, begin, end, windows_[c], pairs);
                }
            }
#pragma omp barrier
            for (int c = 0; c < chunks; ++c)
                if (ran_by_[c] == me) add_up<What>(phys, f, nb, c, rates);
        }
    }

    // rates[i] of chunk c's range: the sums of the chunks whose windows cover i, in chunk order (each
    // earlier chunk whose rows reach i, then c's own), with the walls and gravity.
    template <RatesOf What, class NB>
    void add_up(const PhysicsT& phys, const FluidParticles<Dim>& f, const NB& nb, int c, std::vector<FluidRates<Dim>>& rates) const {
        const Index begin = windows_[c].first, end = ends_[c];
        int lo = c;
        for (int b = 0; b < c; ++b)
            if (windows_[b].end > begin && windows_[b].first < windows_[b].end) { lo = b; break; }
        for (Index i = begin; i < end; ++i) {
            int b = lo;
            while (!windows_[b].covers(i)) ++b;  // c's own window covers i
            FluidRates<Dim> sum = windows_[b][i];
            for (++b; b <= c; ++b) {
                if (!windows_[b].covers(i)) continue;
                const FluidRates<Dim>& r = windows_[b][i];
                sum.dv_dt += r.dv_dt;
                sum.drho_dt += r.drho_dt;
                sum.xsph_dv += r.xsph_dv;
            }
            if constexpr (What == RatesOf::all) add_walls_and_gravity(phys, particle_ref(f, i), nb, sum, near_walls(nb, i), i);
            rates[i] = sum;
        }
    }

    std::vector<std::vector<FluidRates<Dim>>> partial_;  // one per chunk, over its window
    std::vector<RatesWindow<Dim>> windows_;               // where each chunk's partial rates lie
    std::vector<Index> ends_;                             // one past the last row of each chunk
    std::vector<int> ran_by_;                             // the thread that ran each chunk's rows
    std::vector<std::atomic<int>> next_;                  // each thread's queue: its next chunk
};

}  // namespace surge
