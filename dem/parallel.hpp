#pragma once
// How the stages of a step run on threads (OpenMP): each parallel stage is a loop or a team
// body; results never depend on the number of threads.
#include <omp.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hscell::dem {

// Below this many particles a loop runs on one thread: waking a team costs more than it saves.
// Measured on the plain piles (bench/README.md, two threads against one): 0.84 at 2909 grains,
// 1.15 at 5087, 1.1-1.3 at 10 003; at 2048 a 3000-grain pour ran slower on two threads.
constexpr std::size_t kParallelMin = 4096;

// A team only for a long loop with more than one thread to run it; otherwise the loop runs
// inline, outside OpenMP: libgomp makes a futex system call for every parallel region, even
// with one thread or a false if clause (1.6 us a region on this machine, bench/README.md),
// about 5% of a 3000-grain step with its ten regions.
inline bool worth_a_team(std::size_t n) { return n > kParallelMin && omp_get_max_threads() > 1; }

// f(a) for a in [0, count), a static split over a team if worth_a_team(work).
template <class F>
void parallel_for(std::size_t count, std::size_t work, F&& f) {
  if (!worth_a_team(work)) {
    for (std::size_t a = 0; a < count; ++a) f(a);
    return;
  }
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < count; ++a) f(a);
}
template <class F>
void parallel_for(std::size_t n, F&& f) {
  parallel_for(n, n, f);
}

// f(a) for every a in [0, count), as parallel_for; true when any call returned true.
template <class F>
bool parallel_any(std::size_t count, F&& f) {
  bool any = false;
  if (!worth_a_team(count)) {
    for (std::size_t a = 0; a < count; ++a) any = f(a) || any;
    return any;
  }
#pragma omp parallel for schedule(static) reduction(|| : any)
  for (std::size_t a = 0; a < count; ++a) any = f(a) || any;
  return any;
}

// body(me, team) on every thread of a team (or once, as thread 0 of 1, inline).
template <class F>
void parallel_team(std::size_t n, F&& body) {
  if (!worth_a_team(n)) return body(std::size_t{0}, std::size_t{1});
#pragma omp parallel
  body(static_cast<std::size_t>(omp_get_thread_num()), static_cast<std::size_t>(omp_get_num_threads()));
}

// The indices a in [0, count) for which keep(a) holds, in increasing order, written to out, when
// few are expected: one region (one look at each a), each thread collecting a run into its own
// scratch vector, the runs then laid end to end.
template <class Keep>
void parallel_collect(std::size_t count, std::vector<std::uint32_t>& out, std::vector<std::vector<std::uint32_t>>& scratch,
                      Keep&& keep) {
  out.clear();
  if (!worth_a_team(count)) {
    for (std::size_t a = 0; a < count; ++a)
      if (keep(a)) out.push_back(static_cast<std::uint32_t>(a));
    return;
  }
  if (scratch.size() < static_cast<std::size_t>(omp_get_max_threads())) scratch.resize(static_cast<std::size_t>(omp_get_max_threads()));
  std::size_t teams = 1;
  parallel_team(count, [&](std::size_t me, std::size_t team) {
    if (me == 0) teams = team;
    std::vector<std::uint32_t>& mine = scratch[me];
    mine.clear();
    for (std::size_t a = count * me / team, e = count * (me + 1) / team; a < e; ++a)
      if (keep(a)) mine.push_back(static_cast<std::uint32_t>(a));
  });
  for (std::size_t t = 0; t < teams; ++t) out.insert(out.end(), scratch[t].begin(), scratch[t].end());
}

// The indices i in [0, n) for which keep(i) holds, in increasing order, written to out. On a
// team each thread counts, then lists, a run of them, laid end to end: the same list on any
// number of threads (keep is called twice for each i there, so it must not change anything).
template <class Keep>
void parallel_select(std::size_t n, std::vector<std::uint32_t>& out, Keep&& keep) {
  out.clear();
  if (!worth_a_team(n)) {
    for (std::size_t i = 0; i < n; ++i)
      if (keep(i)) out.push_back(static_cast<std::uint32_t>(i));
    return;
  }
  std::vector<std::size_t> before(static_cast<std::size_t>(omp_get_max_threads()) + 1, 0);
  std::size_t teams = 1;
  parallel_team(n, [&](std::size_t me, std::size_t team) {
    if (me == 0) teams = team;
    std::size_t count = 0;
    for (std::size_t i = n * me / team, e = n * (me + 1) / team; i < e; ++i) count += keep(i) ? 1 : 0;
    before[me + 1] = count;
  });
  for (std::size_t t = 0; t < teams; ++t) before[t + 1] += before[t];
  out.resize(before[teams]);
  parallel_for(teams, n, [&](std::size_t t) {
    std::size_t at = before[t];
    for (std::size_t i = n * t / teams, e = n * (t + 1) / teams; i < e; ++i)
      if (keep(i)) out[at++] = static_cast<std::uint32_t>(i);
  });
}

// Where part `part` of `parts` begins when items 0..n-1 are cut into runs of equal cost, item i
// costing 1 + offsets[i+1] - offsets[i] (offsets: n + 1 prefix sums of, e.g., its pairs). A
// static split by count is unbalanced in a pour: the deep, old grains have many contacts, a
// falling batch none.
inline std::size_t balanced_split(const std::vector<std::uint32_t>& offsets, std::size_t part, std::size_t parts) {
  if (offsets.size() < 2) return 0;
  const std::size_t n = offsets.size() - 1;
  if (part >= parts) return n;
  const std::uint64_t total = static_cast<std::uint64_t>(offsets[n]) + n;
  const std::uint64_t target = total * part / parts;
  // The first i whose cost before it, offsets[i] + i (strictly increasing), reaches the target.
  std::size_t lo = 0, hi = n;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (static_cast<std::uint64_t>(offsets[mid]) + mid < target) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

// Part `part` of `parts` of the particles a stage loops over: a run of indices into `active`
// (equal counts), or of particles with equal shares of the pairs (`offsets`, a neighbour list's
// begin(i)) when all are active. Every stage of a step splits its particles this way, on the
// same list: a particle's data then stay in the cache of the core that works on them. Handed
// from core to core between stages, a cache line costs ~190 ns here (a round trip of 380 ns
// between the two cores, measured), and a step touches thousands.
struct ParticleRange {
  const std::uint32_t* index;  // null: a = i
  std::size_t lo, hi;
  std::size_t operator[](std::size_t a) const { return index ? index[a] : a; }
};
// For `n` particles, with `offsets` that may be absent or another list's (the last build's,
// before the particles just inserted are listed): then equal counts.
inline ParticleRange particle_range(const std::vector<std::uint32_t>* offsets, const std::vector<std::uint32_t>* active,
                                    std::size_t n, std::size_t part, std::size_t parts) {
  if (active) {
    const std::size_t m = active->size();
    return {active->data(), m * part / parts, m * (part + 1) / parts};
  }
  if (offsets && offsets->size() == n + 1)
    return {nullptr, balanced_split(*offsets, part, parts), balanced_split(*offsets, part + 1, parts)};
  return {nullptr, n * part / parts, n * (part + 1) / parts};
}
inline ParticleRange particle_range(const std::vector<std::uint32_t>& offsets, const std::vector<std::uint32_t>* active,
                                    std::size_t part, std::size_t parts) {
  return particle_range(&offsets, active, offsets.empty() ? 0 : offsets.size() - 1, part, parts);
}

}  // namespace hscell::dem
