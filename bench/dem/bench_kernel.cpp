// Kernel benchmark: settled piles stepped for a fixed number of steps, the plain pile LAMMPS
// settles (BM_PlainPileStep, bench/dem/make_plain_pile.sh; the headline; BM_PlainPileInSlabs and
// BM_PlainPileMorton with its particles sorted first, run.sort_order) and our pour on the rough
// bottom (BM_SettledPileStep, bench/dem/make_pile.sh). Reports ns per particle-step, time per
// stage, contacts and neighbours per grain, and peak resident memory per grain. A pile that is
// absent is reported as an error naming the script that makes it.
#include <benchmark/benchmark.h>
#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <optional>

#include "dem/parallel.hpp"
#include "pile_world.hpp"

using namespace hscell;

namespace {

long rss_kb() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss;
}
// Peak resident memory before any pile is loaded: the program and its libraries.
const long kBaselineKb = rss_kb();

const dem::World* cached_pile(int n, bench::PileKind kind) {
  static std::map<std::pair<int, bench::PileKind>, std::optional<dem::World>> piles;
  auto it = piles.find({n, kind});
  if (it == piles.end()) it = piles.emplace(std::pair{n, kind}, bench::load_pile(n, 0.3, kind)).first;
  return it->second ? &*it->second : nullptr;
}

// The pairs whose two grains fall in different halves of a two-thread split: what the two
// cores hand each other every step.
std::size_t pairs_between_halves(const dem::NeighborList& nl) {
  const std::size_t s = dem::balanced_split(nl.offsets(), 1, 2);
  std::size_t across = 0;
  for (std::uint32_t i = 0; i + 1 < nl.offsets().size(); ++i)
    for (std::uint32_t k = nl.begin(i); k < nl.end(i); ++k) across += (i < s) != (nl.partner()[k] < s);
  return across;
}

// `sort`: the pile's particles sorted in that order first (run.sort_order), else as in the file.
void step_pile(benchmark::State& state, bench::PileKind kind, std::optional<dem::SortOrder> sort = std::nullopt) {
  const int n = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const dem::World* pile = cached_pile(n, kind);
  if (!pile) {
    state.SkipWithError(("no pile: run " + std::string(bench::pile_maker(kind)) + " " + std::to_string(n)).c_str());
    return;
  }
  omp_set_num_threads(threads);
  dem::World w = *pile;
  if (sort) {
    w.reorder(w.neighbors().cell_order(w.particles(), *sort));
    w.setup();
  }
  state.counters["pairs_between_halves"] = static_cast<double>(pairs_between_halves(w.neighbors()));
  const int steps = 200;
  double seconds = 0;
  std::uint64_t ps = 0;
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < steps; ++k) w.step();
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ps += static_cast<std::uint64_t>(steps) * w.particles().size();
  }
  const auto& p = w.particles();
  std::size_t moving = 0, touching = 0, wall_contacts = 0;
  for (auto f : p.fixed) moving += !f;
  for (auto t : w.neighbors().touching()) touching += t;
  for (const auto& L : w.wall_loads()) wall_contacts += L.contacts;
  state.counters["ns_per_particle_step"] = 1e9 * seconds / static_cast<double>(ps);
  state.counters["pairs_per_grain"] = static_cast<double>(w.neighbors().pairs()) / p.size();
  state.counters["contacts_per_grain"] = static_cast<double>(touching) / p.size();
  state.counters["wall_contacts_per_grain"] = static_cast<double>(wall_contacts) / p.size();
  state.counters["moving"] = static_cast<double>(moving);
  double total = 0;
  for (int s = 0; s < static_cast<int>(dem::Stage::count); ++s) total += w.timers().seconds(static_cast<dem::Stage>(s));
  for (int s = 0; s < static_cast<int>(dem::Stage::count); ++s) {
    double t = w.timers().seconds(static_cast<dem::Stage>(s));
    if (t > 0) state.counters[std::string("frac_") + dem::stage_name(static_cast<dem::Stage>(s))] = t / total;
  }
  // Run one N per process (--benchmark_filter=N:40000/) for this to be that pile's alone: the
  // peak over the baseline holds the cached pile and the copy being stepped, so half of it is
  // one World (particles, neighbour list with histories, per-pair forces, wall histories).
  state.counters["bytes_per_grain"] = 1024.0 * (rss_kb() - kBaselineKb) / 2.0 / p.size();
}

void BM_SettledPileStep(benchmark::State& state) { step_pile(state, bench::PileKind::rough); }
void BM_PlainPileStep(benchmark::State& state) { step_pile(state, bench::PileKind::plain); }
void BM_PlainPileInSlabs(benchmark::State& state) { step_pile(state, bench::PileKind::plain, dem::SortOrder::slabs); }
void BM_PlainPileMorton(benchmark::State& state) { step_pile(state, bench::PileKind::plain, dem::SortOrder::morton); }

// One neighbour rebuild of the settled rough pile, full (partial:0), or partial with the top
// `partial` percent of its grains moved (the awake surface layer of a sleeping pile as a batch
// lands: about 7% on the 40 000-grain pile with sleep.force = 0.5, bench/README.md): the
// rebuild's speed-up on threads, and what the partial search saves.
void BM_NeighborRebuild(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::int64_t pct = state.range(2);
  const bool partial = pct != 0;
  const dem::World* pile = cached_pile(n, bench::PileKind::rough);
  if (!pile) {
    state.SkipWithError(("no pile: run bench/dem/make_pile.sh " + std::to_string(n)).c_str());
    return;
  }
  omp_set_num_threads(static_cast<int>(state.range(1)));
  dem::Particles moved = pile->particles();
  if (partial) {
    std::vector<double> z;
    for (const auto& x : moved.x) z.push_back(x.z);
    const std::size_t below = z.size() * static_cast<std::size_t>(100 - pct) / 100;
    std::nth_element(z.begin(), z.begin() + static_cast<std::ptrdiff_t>(below), z.end());
    const double top = z[below];
    for (auto& x : moved.x)
      if (x.z > top) x.z += 1e-3;
  }
  // As in a sleeping pour, the list rebuilt is a partial build's (one with nothing moved).
  dem::NeighborList last = pile->neighbors();
  last.build(pile->particles(), true);
  for (auto _ : state) {
    state.PauseTiming();
    dem::NeighborList nl = last;
    state.ResumeTiming();
    nl.build(moved, partial);
    benchmark::DoNotOptimize(nl.pairs());
    if (partial && nl.partial_builds() != last.partial_builds() + 1) state.SkipWithError("the partial search was not taken");
  }
  state.counters["grains"] = static_cast<double>(moved.size());
}

}  // namespace

BENCHMARK(BM_NeighborRebuild)
    ->ArgsProduct({{3000, 40000}, {1, 2}, {0, 7, 20}})
    ->ArgNames({"N", "threads", "partial"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);
BENCHMARK(BM_PlainPileStep)
    ->ArgsProduct({{3000, 5000, 10000}, {1, 2}})
    ->ArgNames({"N", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);
BENCHMARK(BM_PlainPileInSlabs)
    ->ArgsProduct({{3000, 10000}, {1, 2}})
    ->ArgNames({"N", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);
BENCHMARK(BM_PlainPileMorton)
    ->ArgsProduct({{3000, 10000}, {1, 2}})
    ->ArgNames({"N", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);
BENCHMARK(BM_SettledPileStep)
    ->ArgsProduct({{3000, 10000, 40000}, {1, 2}})
    ->ArgNames({"N", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

BENCHMARK_MAIN();
