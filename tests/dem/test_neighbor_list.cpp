// The Verlet list against brute force, and contact histories across rebuilds and reordering.
#include <gtest/gtest.h>

#include <cmath>

#include <algorithm>
#include <random>
#include <map>
#include <set>

#include "dem/neighbor_list.hpp"
#include "dem/parallel.hpp"
#include "dem/world.hpp"

using namespace hscell::dem;

namespace {

using IdPair = std::pair<std::uint64_t, std::uint64_t>;

std::set<IdPair> list_pairs(const Particles& p, const NeighborList& nl) {
  std::set<IdPair> s;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::uint32_t k = nl.begin(i); k < nl.end(i); ++k) {
      auto a = p.id[i], b = p.id[nl.partner()[k]];
      EXPECT_TRUE(s.insert({std::min(a, b), std::max(a, b)}).second) << "pair listed twice";
    }
  return s;
}

std::set<IdPair> brute_force(const Particles& p, double extra) {
  std::set<IdPair> s;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      double cut = p.radius[i] + p.radius[j] + extra;
      if (norm2(p.x[i] - p.x[j]) < cut * cut) s.insert({std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j])});
    }
  return s;
}

Particles random_particles(std::size_t n, double box, unsigned seed, bool polydisperse) {
  Particles p;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, box), d(0.6, 1.4);
  for (std::size_t i = 0; i < n; ++i) p.add({{u(rng), u(rng), u(rng)}, {}, {}, polydisperse ? d(rng) : 1.0, 1.0});
  return p;
}

// A bottom and four side walls around x, y in [-b, b].
std::vector<Wall> box_walls(double b) {
  return {{"bottom", {0, 0, 0}, {0, 0, 1}, INFINITY, {}},
          {"x0", {-b, 0, 0}, {1, 0, 0}, INFINITY, {}},
          {"x1", {b, 0, 0}, {-1, 0, 0}, INFINITY, {}},
          {"y0", {0, -b, 0}, {0, 1, 0}, INFINITY, {}},
          {"y1", {0, b, 0}, {0, -1, 0}, INFINITY, {}}};
}

// A small heap of 60 grains settled in a box (many sheared contacts).
World settled_heap(unsigned seed, int steps) {
  WorldConfig cfg;
  World w(cfg, box_walls(2.5));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 60; ++i) w.add_particle({{2.0 * u(rng), 2.0 * u(rng), 1 + 0.5 * i * 0.3}, {}, {}, 1.0, 1.0});
  for (int s = 0; s < steps; ++s) w.step();
  return w;
}

// Orders for Particles::permute: every index but `gone`; all of them backwards.
std::vector<std::uint32_t> all_but(std::size_t n, std::uint32_t gone) {
  std::vector<std::uint32_t> keep;
  for (std::uint32_t i = 0; i < n; ++i)
    if (i != gone) keep.push_back(i);
  return keep;
}
std::vector<std::uint32_t> backwards(std::size_t n) {
  std::vector<std::uint32_t> order(n);
  for (std::uint32_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(n - 1 - i);
  return order;
}

}  // namespace

TEST(NeighborList, EqualsBruteForceDenseAndDilute) {
  for (auto [n, box] : {std::pair<std::size_t, double>{800, 8.0}, {300, 40.0}, {1500, 10.0}}) {
    for (bool poly : {false, true}) {
      Particles p = random_particles(n, box, static_cast<unsigned>(n), poly);
      NeighborList nl(0.3);
      nl.build(p);
      EXPECT_EQ(list_pairs(p, nl), brute_force(p, 0.3)) << "n=" << n << " box=" << box;
    }
  }
}

// A dense, hot, frictional gas with damping: after every step the list still holds every pair in
// contact (so no contact is ever missed between rebuilds), and after many rebuilds it equals
// brute force at each rebuild.
TEST(NeighborList, NeverMissesAContactOverManyStepsAndRebuilds) {
  WorldConfig cfg;
  cfg.gravity = {};
  const double L = 7.0;
  ContactParams wp;
  std::vector<Wall> walls = {{"x0", {0, 0, 0}, {1, 0, 0}, INFINITY, wp}, {"x1", {L, 0, 0}, {-1, 0, 0}, INFINITY, wp},
                             {"y0", {0, 0, 0}, {0, 1, 0}, INFINITY, wp}, {"y1", {0, L, 0}, {0, -1, 0}, INFINITY, wp},
                             {"z0", {0, 0, 0}, {0, 0, 1}, INFINITY, wp}, {"z1", {0, 0, L}, {0, 0, -1}, INFINITY, wp}};
  World w(cfg, walls);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k)
        w.add_particle({{0.6 + 1.15 * i, 0.6 + 1.15 * j, 0.6 + 1.15 * k}, {3 * u(rng), 3 * u(rng), 3 * u(rng)}, {}, 1.0, 1.0});
  std::size_t last_builds = 0, checked_builds = 0;
  for (int s = 0; s < 3000; ++s) {
    w.step();
    const Particles& p = w.particles();
    std::set<IdPair> in_list = list_pairs(p, w.neighbors());
    for (const IdPair& c : brute_force(p, 0.0)) ASSERT_TRUE(in_list.count(c)) << "contact missed at step " << s;
    if (w.neighbors().builds() != last_builds) {
      last_builds = w.neighbors().builds();
      ASSERT_EQ(in_list, brute_force(p, w.neighbors().skin()));
      ++checked_builds;
    }
  }
  EXPECT_GT(checked_builds, 20u);
}

// Sorting the arrays and removing particles (the list told of each permutation, as World does)
// must leave every surviving contact's history as it was, and its orientation right.
TEST(NeighborList, HistorySurvivesRebuildReorderAndRemoval) {
  World w = settled_heap(9, 4000);

  auto histories = [](const Particles& p, const NeighborList& nl) {
    std::map<IdPair, Vec3> h;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::uint32_t k = nl.begin(i); k < nl.end(i); ++k) {
        if (!nl.touching()[k]) continue;
        auto a = p.id[i], b = p.id[nl.partner()[k]];
        h[{std::min(a, b), std::max(a, b)}] = a < b ? nl.history()[k] : -nl.history()[k];
      }
    return h;
  };
  Particles p = w.particles();
  NeighborList nl = w.neighbors();
  auto before = histories(p, nl);
  ASSERT_GT(before.size(), 30u);

  // Drop one particle, then reverse the order of the rest (two permutations before the
  // rebuild, as a pour does when it removes lost grains and sorts), then rebuild.
  const std::uint64_t gone = p.id[7];
  const std::vector<std::uint32_t> keep = all_but(p.size(), 7);
  nl.permute(keep);
  p.permute(keep);
  const std::vector<std::uint32_t> reversed = backwards(p.size());
  nl.permute(reversed);
  p.permute(reversed);
  nl.build(p);
  ASSERT_EQ(p.id[0], w.particles().id.back());
  auto after = histories(p, nl);
  std::size_t compared = 0;
  for (auto& [key, s] : before) {
    if (key.first == gone || key.second == gone) {
      EXPECT_EQ(after.count(key), 0u);
      continue;
    }
    ASSERT_TRUE(after.count(key));
    EXPECT_EQ(after[key].x, s.x);
    EXPECT_EQ(after[key].y, s.y);
    EXPECT_EQ(after[key].z, s.z);
    ++compared;
  }
  EXPECT_GT(compared, 20u);
}

// Without a permutation since the last build the histories are carried by index, within each
// owner's old list; they must be exactly those carried by id, also with grains appended.
TEST(NeighborList, HistoryCarriedByIndexEqualsHistoryCarriedById) {
  World w = settled_heap(4, 3000);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int appended : {0, 5}) {
    Particles p = w.particles();
    for (int a = 0; a < appended; ++a) p.add({{0.3 * a, 0.0, 9.0}, {}, {}, 1.0, 1.0});
    for (std::size_t i = 0; i < p.size(); ++i) p.x[i].x += 0.1 * u(rng);  // moved: the lists differ
    NeighborList by_index = w.neighbors(), by_id = w.neighbors();
    by_id.save_history(p);  // as before a permutation: forces the carry by id
    by_index.build(p);
    by_id.build(p);
    ASSERT_EQ(by_index.partner(), by_id.partner());
    std::size_t carried = 0;
    for (std::size_t k = 0; k < by_id.pairs(); ++k) {
      ASSERT_EQ(by_index.touching()[k], by_id.touching()[k]) << k;
      ASSERT_EQ(by_index.history()[k].x, by_id.history()[k].x) << k;
      ASSERT_EQ(by_index.history()[k].z, by_id.history()[k].z) << k;
      carried += by_id.touching()[k];
    }
    EXPECT_GT(carried, 30u) << appended;
  }
}

// After permutations (a lost grain removed, then the rest reversed, as a pour removes and
// sorts) and grains appended, the histories found through the indices the particles had must be
// exactly those found by their ids, signs turned where the owner changed sides.
TEST(NeighborList, HistoryCarriedThroughPermutationsEqualsHistoryCarriedById) {
  World w = settled_heap(5, 3000);
  Particles p = w.particles();
  NeighborList through = w.neighbors(), by_id = w.neighbors();
  const std::vector<std::uint32_t> keep = all_but(p.size(), 7);
  by_id.save_history(p);
  through.permute(keep);
  p.permute(keep);
  const std::vector<std::uint32_t> reversed = backwards(p.size());
  by_id.save_history(p);
  through.permute(reversed);
  p.permute(reversed);
  for (int a = 0; a < 3; ++a) p.add({{0.3 * a, 0.0, 9.0}, {}, {}, 1.0, 1.0});
  through.build(p);
  by_id.build(p);
  ASSERT_EQ(through.partner(), by_id.partner());
  EXPECT_FALSE(through.carried());  // the pair forces are not carried: all computed anew
  std::size_t carried = 0, nonzero = 0;
  for (std::size_t k = 0; k < by_id.pairs(); ++k) {
    ASSERT_EQ(through.touching()[k], by_id.touching()[k]) << k;
    for (std::size_t c = 0; c < 3; ++c) ASSERT_EQ((&through.history()[k].x)[c], (&by_id.history()[k].x)[c]) << k;
    ASSERT_EQ(std::signbit(through.history()[k].x), std::signbit(by_id.history()[k].x)) << k;
    carried += by_id.touching()[k];
    nonzero += by_id.touching()[k] && by_id.history()[k].x != 0.0;
  }
  EXPECT_GT(carried, 30u);
  EXPECT_GT(nonzero, 30u);
}

// Sorting at rebuilds, in either order, changes only where each grain sits in memory: a heap
// poured with sorting at every rebuild ends where the unsorted one does, grain by grain (to
// rounding: the forces are summed in another order), and the arrays were really reordered.
TEST(NeighborList, SortingForLocalityChangesNothingButTheOrder) {
  auto pour = [](int sort_every, SortOrder order) {
    WorldConfig cfg;
    cfg.sort_every = sort_every;
    cfg.sort_order = order;
    const double b = 3.5;
    World w(cfg, box_walls(b));
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 150; ++i) w.add_particle({{3.0 * u(rng), 3.0 * u(rng), 1 + 0.12 * i}, {}, {}, 1.0, 1.0});
    for (int s = 0; s < 1500; ++s) w.step();
    return w;
  };
  const World plain = pour(0, SortOrder::morton);
  for (const SortOrder order : {SortOrder::morton, SortOrder::slabs}) {
    const World sorted = pour(1, order);
    ASSERT_GT(sorted.neighbors().builds(), 5u);
    std::map<std::uint64_t, std::size_t> where;
    for (std::size_t i = 0; i < plain.particles().size(); ++i) where[plain.particles().id[i]] = i;
    std::size_t moved = 0;
    double worst = 0.0;
    for (std::size_t i = 0; i < sorted.particles().size(); ++i) {
      const std::size_t j = where.at(sorted.particles().id[i]);
      moved += i != j;
      worst = std::max(worst, norm(sorted.particles().x[i] - plain.particles().x[j]));
      worst = std::max(worst, norm(sorted.particles().omega[i] - plain.particles().omega[j]));
    }
    std::printf("    order %d: %zu of %zu grains elsewhere in memory; largest difference %.1e\n", static_cast<int>(order),
                moved, sorted.particles().size(), worst);
    EXPECT_GT(moved, sorted.particles().size() / 2);
    EXPECT_LT(worst, 1e-9);
  }
}

// The slab order runs slab after slab across the grid's longest side, so that the two halves of a
// two-thread split meet at one plane: on a long bed of grains they share fewer pairs than along
// the Morton curve, and in slab order the slab of each grain never decreases.
TEST(NeighborList, SlabOrderCutsALongBedAtOnePlane) {
  WorldConfig cfg;
  cfg.gravity = {};
  World w(cfg, {});
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-0.04, 0.04);
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 8; ++k) w.add_particle({{1.01 * i + u(rng), 1.01 * j + u(rng), 1.01 * k + u(rng)}, {}, {}, 1.0, 1.0});
  w.setup();
  auto between_halves = [](const NeighborList& nl) {
    const std::size_t s = balanced_split(nl.offsets(), 1, 2);
    std::size_t across = 0;
    for (std::uint32_t i = 0; i + 1 < nl.offsets().size(); ++i)
      for (std::uint32_t k = nl.begin(i); k < nl.end(i); ++k) across += (i < s) != (nl.partner()[k] < s);
    return across;
  };
  std::size_t across[2];
  for (const SortOrder order : {SortOrder::morton, SortOrder::slabs}) {
    World sorted = w;
    sorted.reorder(sorted.neighbors().cell_order(sorted.particles(), order));
    sorted.setup();
    across[static_cast<int>(order)] = between_halves(sorted.neighbors());
    if (order != SortOrder::slabs) continue;
    // The grid's cells are 2 r_max + skin wide from the lowest grain: the slab along x.
    double lowest = INFINITY;
    for (const Vec3& x : sorted.particles().x) lowest = std::min(lowest, x.x);
    int last = -1;
    for (const Vec3& x : sorted.particles().x) {
      const int slab = static_cast<int>(std::floor((x.x - lowest) / (1.0 + cfg.skin)));
      ASSERT_GE(slab, last);
      last = slab;
    }
  }
  std::printf("    pairs between the halves: %zu along the curve, %zu in slabs\n", across[0], across[1]);
  EXPECT_LT(across[1], across[0]);
}
