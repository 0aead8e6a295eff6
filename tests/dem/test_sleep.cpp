// Sleeping grains (dem/sleep.hpp): what is frozen is exactly what a full computation gives, at
// every step of an impact on a sleeping bed; load put on a sleeping pile reaches the floor; the
// state survives a checkpoint bit for bit; with sleeping off nothing changes.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "dem/random_stream.hpp"
#include "dem/world.hpp"
#include "box_walls.hpp"
#include "listed_pairs.hpp"
#include "pour_runner.hpp"

using namespace hscell::dem;

namespace {

SleepConfig loose_sleep() {
  SleepConfig s;
  s.enabled = true;
  s.speed = 0.01;
  s.force = 0.05;
  s.time = 0.5;
  s.wake_force = 0.1;
  return s;
}

// A box 8 x 5 with frictional grains; walls frictionless when `slippery`, so that the floor
// carries the whole weight at rest.
World bed(std::size_t n, const SleepConfig& sleep, bool slippery, double mu_roll = 0.0, int sort_every = 0) {
  WorldConfig cfg;
  cfg.sleep = sleep;
  cfg.sort_every = sort_every;
  cfg.pair.roll.mu = mu_roll;
  ContactParams wp;
  wp.roll.mu = mu_roll;
  if (slippery) wp.mu = 0.0;
  const double Lx = 8, Ly = 5;
  std::vector<Wall> walls = hscell::dem::testing::open_box(Lx, Ly, wp);
  World w(cfg, walls);
  RandomStream rng(5);
  std::size_t k = 0;
  for (int z = 0; k < n; ++z)
    for (int y = 0; y < 4 && k < n; ++y)
      for (int x = 0; x < 7 && k < n; ++x, ++k)
        w.add_particle({{0.6 + x * 1.1 + 0.05 * rng.uniform(), 0.6 + y * 1.2, 0.6 + z * 1.1}, {}, {}, 1.0, 1.0});
  return w;
}

void drop_grains(World& w, int count, double z0, RandomStream& rng) {
  for (int k = 0; k < count; ++k)
    w.add_particle({{1.0 + (k % 6) * 1.15 + 0.05 * rng.uniform(), 1.0 + (k / 6 % 3) * 1.3, z0 + (k / 18) * 1.2},
                    {0, 0, -2.0},
                    {},
                    1.0,
                    1.0});
}

// A copy of `w` with every force computed anew: a permutation (the identity) thaws everything,
// and the set-up then computes on a new list whose pairs are matched to the old ones by ids.
World fully_computed(const World& w) {
  World full = w;
  std::vector<std::uint32_t> same(w.particles().size());
  for (std::uint32_t i = 0; i < same.size(); ++i) same[i] = i;
  full.reorder(same);
  full.setup();
  return full;
}

// The largest gap between what the world holds for its frozen grains (forces on them, forces of
// their pairs) and what a full computation of the same state gives. A frozen grain and all its
// neighbours are at rest, so the set-up evaluation (no history advanced) must reproduce them.
double frozen_mismatch(const World& w) {
  const World full = fully_computed(w);
  if (full.sleep().frozen_count() != 0) return INFINITY;
  auto touching_pairs = [](const World& x) {
    std::map<std::pair<std::uint64_t, std::uint64_t>, Vec3> out;
    const NeighborList& nl = x.neighbors();
    for (std::size_t k = 0; k < nl.pairs(); ++k)
      if (nl.touching()[k]) out[{x.particles().id[nl.owner()[k]], x.particles().id[nl.partner()[k]]}] = x.pair_forces().force[k];
    return out;
  };
  const auto pairs_w = touching_pairs(w), pairs_full = touching_pairs(full);
  const std::uint8_t* frozen = w.sleep().frozen();
  double worst = 0;
  const Particles &a = w.particles(), &b = full.particles();
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!frozen[i]) continue;
    worst = std::max({worst, norm(a.f[i] - b.f[i]), norm(a.torque[i] - b.torque[i])});
    for (std::uint32_t k = w.neighbors().begin(i); k < w.neighbors().end(i); ++k) {
      if (!w.neighbors().touching()[k]) continue;
      const auto key = std::make_pair(a.id[i], a.id[w.neighbors().partner()[k]]);
      if (!pairs_full.count(key)) return INFINITY;  // a contact the full computation does not see
      worst = std::max(worst, norm(pairs_w.at(key) - pairs_full.at(key)));
    }
  }
  return worst;
}

double floor_load(const World& w) { return w.wall_loads()[0].normal.z; }

}  // namespace

TEST(Sleep, ASettledBedFallsAsleepAndFreezes) {
  World w = bed(280, loose_sleep(), false);
  for (int s = 0; s < 10000; ++s) w.step();  // 20 tau
  const std::size_t n = w.particles().size();
  EXPECT_GT(w.sleep().sleeping(), 9 * n / 10) << w.sleep().sleeping() << " of " << n;
  EXPECT_GT(w.sleep().frozen_count(), 8 * n / 10) << w.sleep().frozen_count() << " of " << n;
  for (std::size_t i = 0; i < n; ++i) {
    if (w.sleep().asleep()[i]) {
      ASSERT_EQ(norm2(w.particles().v[i]), 0.0) << i;
    }
  }
  EXPECT_LT(frozen_mismatch(w), 1e-9);
  // Every grain asleep: the walls' loads, mostly kept forces of frozen grains, are those of a
  // full computation.
  for (int s = 0; s < 5000 && w.sleep().sleeping() < n; ++s) w.step();
  ASSERT_EQ(w.sleep().sleeping(), n);
  const World full = fully_computed(w);
  ASSERT_EQ(full.sleep().frozen_count(), 0u);
  for (std::size_t k = 0; k < w.wall_loads().size(); ++k) {
    EXPECT_LT(norm(w.wall_loads()[k].normal - full.wall_loads()[k].normal), 1e-9) << k;
    EXPECT_LT(norm(w.wall_loads()[k].tangential - full.wall_loads()[k].tangential), 1e-9) << k;
    EXPECT_EQ(w.wall_loads()[k].contacts, full.wall_loads()[k].contacts) << k;
  }
  EXPECT_GT(w.wall_loads()[0].contacts, 20u);
}

TEST(Sleep, FrozenForcesAreThoseOfAFullComputationThroughAnImpact) {
  World w = bed(280, loose_sleep(), false);
  for (int s = 0; s < 10000; ++s) w.step();
  ASSERT_GT(w.sleep().frozen_count(), 200u);
  RandomStream rng(11);
  drop_grains(w, 36, 12.0, rng);
  double worst = 0;
  std::size_t woken = 0, least_frozen = w.particles().size();
  const std::size_t before = w.sleep().sleeping();
  for (int s = 0; s < 3000; ++s) {
    w.step();
    least_frozen = std::min(least_frozen, w.sleep().frozen_count());
    woken = std::max(woken, before > w.sleep().sleeping() ? before - w.sleep().sleeping() : 0);
    if (s % 5 == 0) worst = std::max(worst, frozen_mismatch(w));
  }
  // The impact woke part of the bed (and unfroze more), and through it all the frozen part held
  // exactly the forces of its state.
  EXPECT_GT(woken, 20u);
  EXPECT_LT(least_frozen, 200u);
  EXPECT_LT(worst, 1e-9);
}

// Sorting the arrays for locality (run.sort_every) while grains sleep: each sort thaws the pile,
// which then freezes again, and through an impact what is frozen still holds exactly the forces
// of its state.
TEST(Sleep, SortingASleepingBedKeepsItsFrozenForcesExact) {
  World w = bed(280, loose_sleep(), false, 0.0, 4);
  for (int s = 0; s < 10000; ++s) w.step();
  ASSERT_GT(w.sleep().frozen_count(), 200u);
  RandomStream rng(11);
  drop_grains(w, 36, 12.0, rng);
  const std::size_t builds = w.neighbors().builds();
  double worst = 0;
  bool thawed = false;
  std::size_t refrozen = 0;
  for (int s = 0; s < 12000; ++s) {
    w.step();
    if (s % 10 == 0) worst = std::max(worst, frozen_mismatch(w));
    if (w.sleep().frozen_count() == 0) thawed = true;
    else if (thawed) refrozen = std::max(refrozen, w.sleep().frozen_count());
  }
  std::size_t elsewhere = 0;
  for (std::size_t i = 0; i < w.particles().size(); ++i) elsewhere += w.particles().id[i] != i;
  EXPECT_GT(w.neighbors().builds(), builds + 8);  // two sorts at least
  EXPECT_GT(elsewhere, w.particles().size() / 2);  // the arrays were reordered
  EXPECT_TRUE(thawed);
  EXPECT_GT(refrozen, 250u);                        // the bed froze again after it woke
  EXPECT_LT(worst, 1e-9);
}

// What the stages loop over is what is not frozen, and what is frozen may be: at every step of an
// impact on a sleeping bed (wake adds what it thaws to the active list, a refresh between
// rebuilds looks only at the active grains), checked by brute force: the active list is the
// non-frozen grains in index order, and a frozen grain and all its neighbours are idle (fixed,
// or asleep since before the step's forces).
TEST(Sleep, TheActiveListAndTheFrozenSetHoldThroughAnImpact) {
  World w = bed(280, loose_sleep(), false);
  RandomStream rng(15);
  std::size_t frozen_before = 0, least_frozen = w.particles().size(), most_frozen_after = 0;
  int least_seen = 0;
  for (int s = 0; s < 22000; ++s) {
    if (s == 10000) frozen_before = w.sleep().frozen_count(), drop_grains(w, 36, 12.0, rng);
    w.step();
    const Particles& p = w.particles();
    const NeighborList& nl = w.neighbors();
    const std::uint8_t* frozen = w.sleep().frozen();
    const std::uint8_t* asleep = w.sleep().asleep();
    auto idle = [&](std::size_t i) { return p.fixed[i] || asleep[i] == 1; };
    std::vector<std::uint32_t> want;
    for (std::uint32_t i = 0; i < p.size(); ++i) {
      if (!frozen[i]) {
        want.push_back(i);
        continue;
      }
      ASSERT_TRUE(idle(i)) << "grain " << i << " frozen but not idle, step " << s;
      for (std::uint32_t k = nl.begin(i); k < nl.end(i); ++k)
        ASSERT_TRUE(idle(nl.partner()[k])) << "grain " << i << " frozen beside a moving grain, step " << s;
      for (std::uint32_t m = nl.rbegin(i); m < nl.rend(i); ++m)
        ASSERT_TRUE(idle(nl.owner()[nl.rpair()[m]])) << "grain " << i << " frozen beside a moving grain, step " << s;
    }
    ASSERT_EQ(*w.sleep().active(), want) << "step " << s;
    if (s < 10000) continue;
    const std::size_t f = w.sleep().frozen_count();
    if (f < least_frozen) least_frozen = f, least_seen = s;
    if (least_seen && s > least_seen) most_frozen_after = std::max(most_frozen_after, f);
  }
  // The bed froze, the impact thawed it and it froze again: both ways of the bookkeeping were used.
  EXPECT_GT(frozen_before, 200u);
  EXPECT_LT(least_frozen, 100u);
  EXPECT_GT(most_frozen_after, 250u);
}

// A rebuild that searches only the grains that moved gives the list a full build gives, pair
// for pair, in the same order and with the same histories, whether it rewrites the list or
// edits it in place; the frozen set renewed after it (looking only at the active, the moved and
// their neighbours) and the walls' candidates (looking only at the moved) are those a look at
// every grain gives: every third step of grains falling onto a sleeping bed, through their
// impact, which wakes it all.
TEST(Sleep, APartialRebuildListsAndFreezesWhatAFullOneDoes) {
  World w = bed(560, loose_sleep(), false);
  for (int s = 0; s < 12000; ++s) w.step();
  ASSERT_GT(w.sleep().frozen_count(), 400u);
  RandomStream rng(14);
  drop_grains(w, 6, 22.0, rng);
  std::size_t partial = 0, compared = 0, frozen_renewed = 0, candidates_kept = 0, in_place = 0;
  for (int s = 0; s < 1800; ++s) {
    w.step();
    if (s % 3) continue;
    NeighborList full = w.neighbors(), part = w.neighbors();
    full.build(w.particles(), false);
    part.build(w.particles(), true);
    const std::size_t n = w.particles().size();
    ASSERT_TRUE(hscell::dem::testing::listed_pairs(full, n) == hscell::dem::testing::listed_pairs(part, n)) << "step " << s;
    in_place += part.edited_in_place();
    Sleep after_part = w.sleep(), after_full = w.sleep();
    after_part.renew(w.particles(), part);
    after_full.renew(w.particles(), full);
    ASSERT_EQ(std::vector<std::uint8_t>(after_full.frozen(), after_full.frozen() + n),
              std::vector<std::uint8_t>(after_part.frozen(), after_part.frozen() + n))
        << "step " << s;
    ASSERT_EQ(*after_full.active(), *after_part.active()) << "step " << s;
    if (part.last_build_partial()) frozen_renewed = std::max(frozen_renewed, after_part.frozen_count());
    // The walls' candidates: the moved looked at, against every grain looked at.
    WallCandidates walls_part = w.wall_candidates(), walls_full = w.wall_candidates();
    walls_part.build(w.particles(), w.walls(), part.skin(), true, part.last_build_partial() ? &part.moved() : nullptr);
    walls_full.build(w.particles(), w.walls(), full.skin(), true);
    ASSERT_EQ(walls_full.of_wall, walls_part.of_wall) << "step " << s;
    for (std::size_t k = 0; k < walls_full.kept.size(); ++k)
      for (std::size_t c = 0; c < walls_full.kept[k].size(); ++c) {
        ASSERT_EQ(walls_full.kept[k][c].touching, walls_part.kept[k][c].touching) << "step " << s;
        ASSERT_EQ(walls_full.kept[k][c].normal.x, walls_part.kept[k][c].normal.x) << "step " << s;
      }
    if (part.last_build_partial())
      for (const auto& list : walls_part.of_wall) candidates_kept = std::max(candidates_kept, list.size());
    partial += part.partial_builds() - w.neighbors().partial_builds();
    ++compared;
  }
  EXPECT_GT(frozen_renewed, 400u);   // the partial renewals had a frozen bed to keep
  EXPECT_GT(candidates_kept, 100u);  // and walls with candidates to keep
  EXPECT_GT(in_place, partial / 4) << in_place << " of " << partial;  // many partial builds edited the list in place
  // The fall went through the partial search, the woken bed through the full one.
  EXPECT_GT(partial, compared / 3) << partial << " of " << compared;
  EXPECT_LT(partial, compared) << partial << " of " << compared;
  EXPECT_GT(w.neighbors().partial_builds(), 5u);
}

TEST(Sleep, LoadPutOnASleepingBedReachesTheFloor) {
  // Frictionless walls: at rest the floor carries the weight of every grain, however many of
  // them sleep. A sleeper left out of the load's path would leave the added weight hanging.
  World w = bed(280, loose_sleep(), true);
  for (int s = 0; s < 10000; ++s) w.step();
  ASSERT_GT(w.sleep().frozen_count(), 200u);
  RandomStream rng(12);
  drop_grains(w, 72, 12.0, rng);
  for (int s = 0; s < 15000; ++s) w.step();
  const double weight = static_cast<double>(w.particles().size());
  double load = 0;
  for (int s = 0; s < 250; ++s) w.step(), load += floor_load(w) / 250;
  EXPECT_GT(w.sleep().sleeping(), w.particles().size() / 2);
  // Each sleeper may hold back less than wake_force m g; the bed rests on a few hundred.
  EXPECT_NEAR(load / weight, 1.0, 0.01) << "floor " << load << ", weight " << weight;
}

// Frozen pairs keep their forces and torques, rolling torques included: they are state.
void checkpoint_continues_bit_for_bit(double mu_roll) {
  World a = bed(280, loose_sleep(), false, mu_roll);
  for (int s = 0; s < 6000; ++s) a.step();
  RandomStream rng(13);
  drop_grains(a, 36, 12.0, rng);
  for (int s = 0; s < 300; ++s) a.step();
  ASSERT_GT(a.sleep().sleeping(), 0u);
  hscell::BinaryWriter out;
  a.save(out);
  World b = bed(0, loose_sleep(), false, mu_roll);
  hscell::BinaryReader in(out.bytes(), "memory");
  b.load(in);
  for (int s = 0; s < 2000; ++s) a.step(), b.step();
  ASSERT_EQ(a.particles().size(), b.particles().size());
  for (std::size_t i = 0; i < a.particles().size(); ++i) {
    ASSERT_EQ(a.particles().x[i].x, b.particles().x[i].x) << i;
    ASSERT_EQ(a.particles().x[i].z, b.particles().x[i].z) << i;
    ASSERT_EQ(a.sleep().asleep()[i], b.sleep().asleep()[i]) << i;
  }
  EXPECT_EQ(floor_load(a), floor_load(b));
}

TEST(Sleep, ACheckpointContinuesBitForBit) { checkpoint_continues_bit_for_bit(0.0); }
TEST(Sleep, ACheckpointWithRollingResistanceContinuesBitForBit) { checkpoint_continues_bit_for_bit(0.1); }

TEST(Sleep, OffChangesNothing) {
  // The same bed with sleeping off and with thresholds no grain can meet: bit for bit.
  SleepConfig never = loose_sleep();
  never.speed = 1e-300;
  World a = bed(280, SleepConfig{}, false), b = bed(280, never, false);
  for (int s = 0; s < 3000; ++s) a.step(), b.step();
  EXPECT_EQ(b.sleep().sleeping(), 0u);
  for (std::size_t i = 0; i < a.particles().size(); ++i) ASSERT_EQ(a.particles().x[i].z, b.particles().x[i].z) << i;
}

// The cost a pour reports ("N% computed" on a sleeping batch's line): every particle-step without
// sleeping; on a bed asleep, only the grains not frozen, step by step.
TEST(Sleep, ComputedParticleStepsCountOnlyWhatIsNotFrozen) {
  World off = bed(280, SleepConfig{}, false);
  for (int s = 0; s < 500; ++s) off.step();
  EXPECT_EQ(off.computed_particle_steps(), off.particle_steps());
  World w = bed(280, loose_sleep(), false);
  const std::size_t n = w.particles().size();
  for (int s = 0; s < 15000 && w.sleep().frozen_count() < n / 2; ++s) w.step();
  ASSERT_GT(w.sleep().frozen_count(), n / 2);
  ASSERT_LT(w.sleep().frozen_count(), n);  // some are computed
  const std::uint64_t c0 = w.computed_particle_steps(), p0 = w.particle_steps();
  int checked = 0;
  for (int s = 0; s < 300; ++s) {
    const std::size_t builds = w.neighbors().builds(), frozen = w.sleep().frozen_count();
    const std::uint64_t before = w.computed_particle_steps();
    w.step();
    // A step computes what was not frozen at its start (grains thaw only after its forces), unless
    // a rebuild renewed the frozen set first.
    if (w.neighbors().builds() != builds) continue;
    ASSERT_EQ(w.computed_particle_steps() - before, n - frozen) << "step " << s;
    ++checked;
  }
  EXPECT_GT(checked, 250);
  EXPECT_EQ(w.particle_steps() - p0, 300u * n);
  EXPECT_LT(w.computed_particle_steps() - c0, 300u * n / 2);
}

// A held pile stays awake however still it is, and falls asleep again once released; a world
// that stops sleeping integrates its sleepers again.
TEST(Sleep, WakingAllHoldsThePileAwakeUntilReleased) {
  World w = bed(280, loose_sleep(), false);
  for (int s = 0; s < 10000; ++s) w.step();
  const std::size_t n = w.particles().size();
  ASSERT_GT(w.sleep().sleeping(), 9 * n / 10);
  World never_slept_from_here = w;
  w.wake_all_and_hold();
  EXPECT_EQ(w.sleep().sleeping(), 0u);
  EXPECT_EQ(w.sleep().frozen_count(), 0u);
  for (int s = 0; s < 2000; ++s) w.step();  // 4 tau, eight times sleep.time
  EXPECT_EQ(w.sleep().sleeping(), 0u);
  EXPECT_EQ(w.sleep().frozen_count(), 0u);
  w.release_sleep();
  for (int s = 0; s < 1000; ++s) w.step();
  EXPECT_GT(w.sleep().sleeping(), 9 * n / 10);

  // Stopped sleeping, every grain is integrated again: sleepers, whose speed sleeping had set to
  // zero, move under what is left of their net force.
  std::vector<std::size_t> sleepers;
  for (std::size_t i = 0; i < n; ++i)
    if (never_slept_from_here.sleep().asleep()[i]) sleepers.push_back(i);
  ASSERT_GT(sleepers.size(), 9 * n / 10);
  never_slept_from_here.stop_sleeping();
  EXPECT_FALSE(never_slept_from_here.sleep().enabled());
  never_slept_from_here.step();
  std::size_t moving = 0;
  for (std::size_t i : sleepers) moving += norm2(never_slept_from_here.particles().v[i]) > 0.0;
  EXPECT_GT(moving, sleepers.size() / 2);
}

// The weight balance, (F_b + wall friction - weight) / weight, averaged over `window` tau of steps.
double weight_balance(World& w, double window) {
  const auto steps = std::llround(window / w.config().dt);
  double up = 0, weight = 0;
  for (std::int64_t k = 0; k < steps; ++k) {
    w.step();
    const WallForces f = cell_wall_forces(w);
    up += f.F_b + f.wall_friction_z;
  }
  const Particles& p = w.particles();
  for (std::size_t i = 0; i < p.size(); ++i) weight += p.fixed[i] ? 0.0 : p.mass[i];
  return (up / static_cast<double>(steps) - weight) / weight;
}

// sleep.relax_time: each batch is measured with every grain awake, after the relaxation; between
// measurements the pile sleeps as before.
TEST(Sleep, APourWithRelaxTimeMeasuresItsPileAwake) {
  Scene s = hscell::dem::testing::small_pour(600, 200, 2);
  s.sleep.enabled = true;
  s.sleep.relax_time = 2.0;
  std::size_t most_asleep = 0;
  const std::vector<BatchRecord> relaxed = hscell::dem::testing::run_pour(
      s, [&](const World& w, const PourProtocol&, bool, bool) { most_asleep = std::max(most_asleep, w.sleep().sleeping()); });
  ASSERT_EQ(relaxed.size(), 3u);
  EXPECT_GT(most_asleep, 150u);  // the pile slept while it settled
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(relaxed[k].asleep, 0u) << k;
}

// What the relaxation is for: a sleeping pile's frozen contacts hold what they held when they
// froze, and break the weight balance; woken and held awake for relax_time, the same pile
// balances its weight again. Each pile measured asleep and then relaxed, each averaged over 2
// tau of steps, three seeds (a pour's batch records differ from another pour's by more than the
// bias: measured 3e-5 to 1.3e-3 asleep, at most 2.6e-4 relaxed, over twelve such piles; these
// three: a mean of 7e-4 asleep, 3e-5 relaxed).
TEST(Sleep, RelaxingASleepingPileRestoresItsWeightBalance) {
  double asleep = 0, relaxed = 0, worst_relaxed = 0;
  for (std::int64_t seed = 1; seed <= 3; ++seed) {
    Scene s = hscell::dem::testing::small_pour(600, 200, seed);
    s.sleep.enabled = true;
    resolve_defaults(s);
    validate_scene(s);
    World w = make_world(s);
    PourProtocol pour(s);
    std::atomic<bool> stop{false};
    hscell::Progress quiet(hscell::Progress::Mode::quiet);
    pour.run(w, stop, [](const BatchRecord&, const World&) {}, quiet, {});
    ASSERT_GT(w.sleep().sleeping(), 150u) << seed;
    asleep += std::fabs(weight_balance(w, 2.0)) / 3;
    w.wake_all_and_hold();
    for (int k = 0; k < 1000; ++k) w.step();  // relax_time = 2
    const double r = std::fabs(weight_balance(w, 2.0));
    relaxed += r / 3;
    worst_relaxed = std::max(worst_relaxed, r);
  }
  EXPECT_GT(asleep, 2e-4);
  EXPECT_LT(relaxed, asleep / 4) << "asleep " << asleep << ", relaxed " << relaxed;
  EXPECT_LT(worst_relaxed, 5e-4);
}
