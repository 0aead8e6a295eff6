// Results do not depend on the number of threads: pair forces are computed per pair and summed
// in a fixed order, wall loads per fixed chunk. A world large enough to run in parallel
// (above kParallelMin) is stepped with one and with two threads and must agree bit for bit.
#include <gtest/gtest.h>
#include <omp.h>

#include "dem/parallel.hpp"
#include "dem/random_stream.hpp"
#include "dem/world.hpp"
#include "box_walls.hpp"
#include "listed_pairs.hpp"

using namespace hscell::dem;

namespace {

World settling_box(std::size_t n) {
  WorldConfig cfg;
  ContactParams wp;
  const double Lx = 30, Ly = 6;
  std::vector<Wall> walls = hscell::dem::testing::open_box(Lx, Ly, wp);
  World w(cfg, walls);
  RandomStream rng(3);
  std::size_t k = 0;
  for (int z = 0; k < n; ++z)
    for (int y = 0; y < 5 && k < n; ++y)
      for (int x = 0; x < 28 && k < n; ++x, ++k)
        w.add_particle({{0.6 + x * 1.03 + 0.02 * rng.uniform(), 0.6 + y * 1.1, 0.55 + z * 1.02},
                        {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 0)},
                        {},
                        1.0,
                        1.0});
  return w;
}

// A layer of touching rows on the floor, every tenth grain sent sideways: most of the layer
// falls asleep at once, the moving grains hit and wake others.
World jostled_layer(std::size_t n, SleepConfig sleep) {
  WorldConfig cfg;
  cfg.sleep = sleep;
  ContactParams wp;
  const double Lx = 62, Ly = 1.05 * static_cast<double>(n / 62 + 1) + 0.2;
  std::vector<Wall> walls = hscell::dem::testing::open_box(Lx, Ly, wp);
  World w(cfg, walls);
  for (std::size_t k = 0; k < n; ++k)
    w.add_particle({{0.5 + static_cast<double>(k % 62), 0.6 + 1.05 * static_cast<double>(k / 62), 0.5},
                    k % 10 == 0 ? Vec3{0.0, 0.5, 0.0} : Vec3{},
                    {},
                    1.0,
                    1.0});
  return w;
}

}  // namespace

TEST(Threads, OneAndTwoThreadsAgreeBitForBit) {
  const std::size_t n = 3 * kParallelMin / 2;
  World a = settling_box(n), b = settling_box(n);
  omp_set_num_threads(1);
  for (int s = 0; s < 300; ++s) a.step();
  omp_set_num_threads(2);
  for (int s = 0; s < 300; ++s) b.step();
  omp_set_num_threads(1);
  ASSERT_EQ(a.particles().size(), b.particles().size());
  std::size_t touching = 0;
  for (auto t : a.neighbors().touching()) touching += t;
  EXPECT_GT(touching, n / 4);  // colliding and settling: the kernels did real work
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(a.particles().x[i].x, b.particles().x[i].x) << i;
    ASSERT_EQ(a.particles().x[i].z, b.particles().x[i].z) << i;
    ASSERT_EQ(a.particles().omega[i].y, b.particles().omega[i].y) << i;
  }
  for (std::size_t k = 0; k < a.wall_loads().size(); ++k) EXPECT_EQ(a.wall_loads()[k].normal.z, b.wall_loads()[k].normal.z);
}

// With sleeping grains the stages loop over the particles that are not frozen, split by count:
// still independent of the number of threads.
TEST(Threads, OneAndTwoThreadsAgreeBitForBitWithSleepingGrains) {
  const std::size_t n = 3 * kParallelMin / 2;
  SleepConfig sleep;
  sleep.enabled = true;
  World a = jostled_layer(n, sleep), b = jostled_layer(n, sleep);
  std::size_t most_frozen = 0;
  omp_set_num_threads(1);
  for (int s = 0; s < 800; ++s) a.step();
  omp_set_num_threads(2);
  for (int s = 0; s < 800; ++s) b.step(), most_frozen = std::max(most_frozen, b.sleep().frozen_count());
  omp_set_num_threads(1);
  EXPECT_GT(b.sleep().sleeping(), n / 2) << b.sleep().sleeping();
  EXPECT_GT(most_frozen, n / 10) << most_frozen;
  EXPECT_LT(b.sleep().sleeping(), n) << "nothing woke";
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(a.particles().x[i].x, b.particles().x[i].x) << i;
    ASSERT_EQ(a.particles().x[i].z, b.particles().x[i].z) << i;
    ASSERT_EQ(a.sleep().asleep()[i], b.sleep().asleep()[i]) << i;
  }
  for (std::size_t k = 0; k < a.wall_loads().size(); ++k) EXPECT_EQ(a.wall_loads()[k].normal.z, b.wall_loads()[k].normal.z);
}

TEST(Threads, BalancedSplitCoversEveryItemOnceWithEqualCost) {
  // Costs as in a pour: a deep pile of grains with many pairs, then a falling batch with none.
  std::vector<std::uint32_t> offsets = {0};
  for (int i = 0; i < 3000; ++i) offsets.push_back(offsets.back() + (i < 2500 ? 5 + i % 4 : 0));
  const std::size_t n = offsets.size() - 1;
  for (std::size_t parts : {1u, 2u, 3u, 7u}) {
    std::vector<int> covered(n, 0);
    const double share = (static_cast<double>(offsets[n]) + n) / parts;
    for (std::size_t t = 0; t < parts; ++t) {
      const std::size_t lo = balanced_split(offsets, t, parts), hi = balanced_split(offsets, t + 1, parts);
      ASSERT_LE(lo, hi);
      ASSERT_LE(hi, n);
      for (std::size_t i = lo; i < hi; ++i) ++covered[i];
      const double cost = static_cast<double>(offsets[hi] - offsets[lo]) + static_cast<double>(hi - lo);
      EXPECT_NEAR(cost, share, 9.0) << parts << " parts, part " << t;  // within one item's cost
    }
    // Every item in exactly one part: nothing left out, nothing done twice.
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(covered[i], 1) << parts << " parts, item " << i;
  }
  EXPECT_EQ(balanced_split({}, 0, 2), 0u);
  EXPECT_EQ(balanced_split({0}, 1, 2), 0u);
}

TEST(Threads, ParallelSelectAndCollectListWhatALoopListsOnAnyTeam) {
  // Above kParallelMin items, so that two threads make a team; an irregular pattern with runs,
  // and a sparse one (collect's case: the few sleepers pushed awake in a step).
  const std::size_t n = 3 * kParallelMin + 17;
  std::vector<std::uint8_t> dense(n), sparse(n);
  for (std::size_t i = 0; i < n; ++i) {
    dense[i] = (i * 7919 % 13 < 4) || (i > n / 2 && i < n / 2 + 300);
    sparse[i] = i * 104729 % 997 == 3 || i == n - 1;
  }
  std::vector<std::vector<std::uint32_t>> scratch;
  for (const std::vector<std::uint8_t>* flag : {&dense, &sparse}) {
    std::vector<std::uint32_t> loop;
    for (std::size_t i = 0; i < n; ++i)
      if ((*flag)[i]) loop.push_back(static_cast<std::uint32_t>(i));
    ASSERT_GT(loop.size(), 5u);
    for (int threads : {1, 2, 3}) {
      omp_set_num_threads(threads);
      std::vector<std::uint32_t> out = {99, 98};  // what was there is replaced
      parallel_select(n, out, [&](std::size_t i) { return (*flag)[i] != 0; });
      EXPECT_EQ(out, loop) << threads << " threads, select";
      out = {99, 98};
      parallel_collect(n, out, scratch, [&](std::size_t i) { return (*flag)[i] != 0; });
      EXPECT_EQ(out, loop) << threads << " threads, collect";
    }
  }
  omp_set_num_threads(1);
}

// A rebuild on a team searches runs of rows (or of the moved grains) on each thread and lays
// them end to end: the list, its owners, reverse index and carried histories are those of one
// thread, full, partial and partial in place (a second move of many grains, of a few by more, or
// of the lowest grain, which moves the grid's corner and so some grains' cells), and the full
// list is every pair within the skin (brute force).
TEST(Threads, OneAndTwoThreadsBuildTheSameNeighbourList) {
  const std::size_t n = 2 * kParallelMin;
  Particles p;
  RandomStream rng(21);
  for (std::size_t i = 0; i < n; ++i)
    p.add({{rng.uniform(0, 40), rng.uniform(0, 6), rng.uniform(0, 35)}, {}, {}, rng.uniform(0.9, 1.1), 1.0});
  for (std::size_t i = 0; i < n; i += 9) p.fixed[i] = 1;
  omp_set_num_threads(1);
  NeighborList first(0.3, 2);
  first.build(p);
  for (std::size_t k = 0; k < first.pairs(); k += 3) {
    first.touching()[k] = 1;
    first.history()[2 * k] = {double(k), 1.0, -2.0};
    first.history()[2 * k + 1] = {0.5, double(k % 7), 3.0};
  }
  std::size_t brute = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const double cut = p.radius[i] + p.radius[j] + 0.3;
      brute += !(p.fixed[i] && p.fixed[j]) && norm2(p.x[i] - p.x[j]) < cut * cut;
    }
  ASSERT_EQ(first.pairs(), brute);
  ASSERT_GT(brute, n);  // dense enough that rows are long
  // Moved twice, each time by less than the skin, the lowest grain along each axis kept where it
  // was (so the cells are the same): the second partial build edits the first's list in place,
  // each block having room for its changes.
  auto move_some = [&](const Particles& from, std::size_t every) {
    Particles out = from;
    for (std::size_t i = 1; i < n; i += every)
      out.x[i] += Vec3{rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1)};
    return out;
  };
  std::size_t lowest[3] = {0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    if (p.x[i].x < p.x[lowest[0]].x) lowest[0] = i;
    if (p.x[i].y < p.x[lowest[1]].y) lowest[1] = i;
    if (p.x[i].z < p.x[lowest[2]].z) lowest[2] = i;
  }
  auto keep_box = [&](Particles& q) {
    for (std::size_t i = 0; i < n; ++i)
      q.x[i] = {std::max(q.x[i].x, p.x[lowest[0]].x), std::max(q.x[i].y, p.x[lowest[1]].y),
                std::max(q.x[i].z, p.x[lowest[2]].z)};
    for (std::size_t a : lowest) q.x[a] = p.x[a];
  };
  Particles moved = move_some(p, 5), moved_again = move_some(moved, 11);
  keep_box(moved);
  keep_box(moved_again);
  Particles moved_few = moved, moved_corner = moved;
  for (std::size_t i = 3; i < n; i += n / 12)
    moved_few.x[i] += Vec3{rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)};
  keep_box(moved_few);
  moved_corner.x[lowest[0]].x -= 1.2;  // the corner half a cell lower: about half the grains change cells
  const Particles* second[5] = {nullptr, nullptr, &moved_again, &moved_few, &moved_corner};
  for (int kind = 0; kind < 5; ++kind) {
    NeighborList one = first, two = first;
    const bool partial = kind > 0;
    auto build_on = [&](int threads, NeighborList& nl) {
      omp_set_num_threads(threads);
      nl.build(moved, partial);
      if (second[kind]) nl.build(*second[kind], true);
      omp_set_num_threads(1);
    };
    build_on(1, one);
    build_on(2, two);
    EXPECT_EQ(one.partial_builds(), static_cast<std::size_t>(std::min(kind, 2)));
    EXPECT_EQ(two.partial_builds(), one.partial_builds());
    EXPECT_EQ(one.edited_in_place(), kind >= 2);
    EXPECT_EQ(two.edited_in_place(), kind >= 2);
    ASSERT_EQ(one.offsets(), two.offsets()) << kind;
    ASSERT_EQ(one.partner(), two.partner()) << kind;
    ASSERT_EQ(one.owner(), two.owner()) << kind;
    ASSERT_EQ(one.roffsets(), two.roffsets()) << kind;
    ASSERT_EQ(one.rpair(), two.rpair()) << kind;
    ASSERT_EQ(one.touching(), two.touching()) << kind;
    for (std::size_t k = 0; k < one.history().size(); ++k) {
      ASSERT_EQ(one.history()[k].x, two.history()[k].x) << k;
      ASSERT_EQ(one.history()[k].y, two.history()[k].y) << k;
    }
    // Searching only the moved, in place or not, finds what a full build does.
    NeighborList full = first;
    full.build(moved);
    if (second[kind]) full.build(*second[kind]);
    ASSERT_TRUE(hscell::dem::testing::listed_pairs(one, n) == hscell::dem::testing::listed_pairs(full, n)) << kind;
    std::size_t carried = 0;
    for (auto t : two.touching()) carried += t;
    EXPECT_GT(carried, first.pairs() / 4) << kind;
  }
}

// The frictional step compares its contacts with those of the evaluation just before it
// (PairForceBuffer::LastContacts). A team that changes from step to step (two threads, one, two)
// must not compare a thread's contacts with those it found two evaluations ago: every pair's flag
// still says whether its grains overlap, and the run is the one-thread run bit for bit.
TEST(Threads, ATeamThatChangesBetweenStepsKeepsEveryPairsFlag) {
  const std::size_t n = 3 * kParallelMin / 2;
  World a = settling_box(n), b = settling_box(n);
  omp_set_num_threads(1);
  for (int s = 0; s < 200; ++s) b.step();
  std::size_t changes = 0;
  std::vector<std::uint8_t> before;
  for (int s = 0; s < 200; ++s) {
    omp_set_num_threads(s % 2 ? 1 : 2);
    a.step();
    const NeighborList& nl = a.neighbors();
    const Particles& p = a.particles();
    for (std::uint32_t k = 0; k < nl.pairs(); ++k)
      ASSERT_EQ(nl.touching()[k] != 0, hscell::dem::testing::overlaps(p, nl, k)) << "step " << s << ", pair " << k;
    if (before.size() == nl.pairs())
      for (std::uint32_t k = 0; k < nl.pairs(); ++k) changes += before[k] != nl.touching()[k];
    before = nl.touching();
  }
  omp_set_num_threads(1);
  std::printf("    %zu flags changed from one step to the next\n", changes);
  EXPECT_GT(changes, 100u);
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(a.particles().x[i].x, b.particles().x[i].x) << i;
    ASSERT_EQ(a.particles().x[i].z, b.particles().x[i].z) << i;
    ASSERT_EQ(a.particles().omega[i].y, b.particles().omega[i].y) << i;
  }
}
