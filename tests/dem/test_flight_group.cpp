// The flight group (dem/flight_group.hpp): a batch falling in one piece onto a bed rebuilds the
// neighbour list far less often, and still no grain-grain or grain-wall contact is ever missed:
// at every step the pairs that touch (brute force over all pairs) are in the list, and each
// wall's contacts (brute force over all grains) are the ones its kernel computed.
#include <gtest/gtest.h>

#include <random>

#include "box_walls.hpp"
#include "common/binary_io.hpp"
#include "dem/world.hpp"

using namespace hscell::dem;

namespace {

constexpr double kLx = 12.0, kLy = 4.0;

struct CloudScene {
  bool flight_group = true;
  std::size_t cloud = 40;
  double height = 14.0;
  Vec3 drift{};
  // Cloud diameters 0.8-1.2, the bed's lower layer fixed, sleeping grains, a bottom plate that
  // ends at x = 10 and a right wall leaning outward.
  bool varied = false;
};

// A bed of grains on the floor and, `height` above it, a cloud of `cloud` grains at random places
// in a box (not overlapping), all at rest but for the cloud's common `drift`.
World bed_and_cloud(const CloudScene& c) {
  WorldConfig cfg;
  cfg.pair.mu = 0.5;
  cfg.flight_group = c.flight_group;
  if (c.varied) cfg.sleep.enabled = true;
  ContactParams wp = cfg.pair;
  std::vector<Wall> walls = hscell::dem::testing::open_box(kLx, kLy, wp);
  if (c.varied) {
    walls[0].x_max = 10.0;
    walls[4].normal = {-0.8, 0.0, 0.6};
  }
  World w(cfg, walls);
  for (int i = 0; i < 11; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 2; ++k) {
        ParticleInit g{{0.6 + 1.05 * i, 0.8 + 1.2 * j, 0.5 + 1.02 * k}, {}, {}, 1.0, 1.0};
        g.fixed = c.varied && k == 0;
        w.add_particle(g);
      }
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ux(0.6, 5.0), uy(0.65, kLy - 0.65), uz(c.height, c.height + 3.0), ud(0.8, 1.2);
  std::vector<Vec3> placed;
  std::vector<double> diameter;
  while (placed.size() < c.cloud) {
    const Vec3 x{ux(rng), uy(rng), uz(rng)};
    const double d = c.varied ? ud(rng) : 1.0;
    bool free = true;
    for (std::size_t k = 0; k < placed.size(); ++k) {
      const double gap = 0.5 * (d + diameter[k]) + 0.05;
      free = free && norm2(x - placed[k]) > gap * gap;
    }
    if (!free) continue;
    placed.push_back(x);
    diameter.push_back(d);
    w.add_particle({x, c.drift, {}, d, d * d * d});
  }
  return w;
}

World bed_and_cloud(bool flight_group, std::size_t cloud, double height, Vec3 drift) {
  return bed_and_cloud(CloudScene{flight_group, cloud, height, drift});
}

std::size_t touching_pairs_missed(const World& w) {
  const Particles& p = w.particles();
  const NeighborList& nl = w.neighbors();
  std::size_t missed = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double rs = p.radius[i] + p.radius[j];
      if (norm2(p.x[i] - p.x[j]) >= rs * rs || (p.fixed[i] && p.fixed[j])) continue;
      bool listed = false;
      for (std::uint32_t k = nl.begin(i); k < nl.end(i); ++k) listed = listed || nl.partner()[k] == j;
      missed += !listed;
    }
  return missed;
}

// Grains on each wall by brute force, against the contacts its kernel summed in the last step.
// Positions are those the forces were computed at (the step's drift comes before its forces).
bool wall_contacts_all_computed(const World& w, const std::vector<Vec3>& x_at_forces) {
  const Particles& p = w.particles();
  for (std::size_t k = 0; k < w.walls().size(); ++k) {
    const Wall& wall = w.walls()[k];
    std::size_t touching = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      touching += !p.fixed[i] && wall.gap(x_at_forces[i]) < p.radius[i] && wall.covers(x_at_forces[i]);
    if (touching != w.wall_loads()[k].contacts) return false;
  }
  return true;
}

struct Fall {
  std::size_t builds = 0;
  std::size_t missed_pairs = 0;
  std::size_t steps_with_wall_missed = 0;
};

// Steps until the cloud has landed and settled a little; after each step's drift the pair and
// wall contacts are checked against brute force.
Fall fall(World& w, int steps) {
  Fall f;
  const std::size_t builds0 = w.neighbors().builds();
  for (int s = 0; s < steps; ++s) {
    w.step();
    // The forces of this step were computed at the current positions (Verlet's second half
    // kick changes only velocities).
    f.missed_pairs += touching_pairs_missed(w);
    f.steps_with_wall_missed += !wall_contacts_all_computed(w, w.particles().x);
  }
  f.builds = w.neighbors().builds() - builds0;
  return f;
}

}  // namespace

TEST(FlightGroup, ListsEveryContactOfABatchFallingOntoAPile) {
  // Straight down, and with a drift toward the right wall (the group's approach to a wall it
  // was not near, and its horizontal reach).
  for (const Vec3 drift : {Vec3{0, 0, 0}, Vec3{2.0, 0.0, 0.0}}) {
    World plain = bed_and_cloud(false, 40, 14.0, drift), grouped = bed_and_cloud(true, 40, 14.0, drift);
    // 4 tau of fall, 8 d: the cloud is still above the bed. LAMMPS's test rebuilds every 0.15 d.
    const Fall a = fall(plain, 2000), b = fall(grouped, 2000);
    EXPECT_GT(a.builds, 40u);
    EXPECT_LT(3 * b.builds, a.builds) << "grouped " << b.builds << ", plain " << a.builds;
    // The landing, and the cloud's grains settling on the bed and against the walls.
    const Fall a2 = fall(plain, 3000), b2 = fall(grouped, 3000);
    for (const Fall& f : {a, b, a2, b2}) {
      EXPECT_EQ(f.missed_pairs, 0u) << "drift " << drift.x;
      EXPECT_EQ(f.steps_with_wall_missed, 0u) << "drift " << drift.x;
    }
    std::size_t high = 0;
    for (const Vec3& x : grouped.particles().x) high += x.z > 6.0;
    EXPECT_EQ(high, 0u) << "the cloud has landed";
  }
}

// The same with mixed radii, fixed grains under the bed, sleeping grains (the rebuild test over
// the awake ones), a bottom plate that ends under the drifting cloud (members beyond its x range)
// and a leaning wall.
TEST(FlightGroup, ListsEveryContactWithMixedRadiiFixedGrainsSleepersAndBoundedOrLeaningWalls) {
  CloudScene c;
  c.varied = true;
  c.drift = {2.0, 0.0, 0.0};
  World plain = [&] { CloudScene o = c; o.flight_group = false; return bed_and_cloud(o); }();
  World grouped = bed_and_cloud(c);
  const Fall a = fall(plain, 2000), b = fall(grouped, 2000);
  EXPECT_LT(2 * b.builds, a.builds) << "grouped " << b.builds << ", plain " << a.builds;
  EXPECT_GT(grouped.sleep().sleeping(), 20u) << "the bed slept while the cloud fell";
  std::size_t beyond_the_plate = 0;  // in the air, out of the plate's x range
  for (const Vec3& x : grouped.particles().x) beyond_the_plate += x.z > 4.0 && x.x > 10.0 + grouped.config().skin;
  EXPECT_GT(beyond_the_plate, 0u);
  const Fall a2 = fall(plain, 3000), b2 = fall(grouped, 3000);
  for (const Fall& f : {a, b, a2, b2}) {
    EXPECT_EQ(f.missed_pairs, 0u);
    EXPECT_EQ(f.steps_with_wall_missed, 0u);
  }
}

TEST(FlightGroup, ACheckpointTakenInFlightContinuesBitForBit) {
  World a = bed_and_cloud(true, 40, 14.0, {});
  for (int s = 0; s < 1200; ++s) a.step();  // the cloud is in the air
  hscell::BinaryWriter out;
  a.save(out);
  World b = bed_and_cloud(true, 0, 14.0, {});
  hscell::BinaryReader in(out.bytes(), "memory");
  b.load(in);
  for (int s = 0; s < 2500; ++s) a.step(), b.step();
  ASSERT_EQ(a.particles().size(), b.particles().size());
  EXPECT_EQ(a.neighbors().builds(), b.neighbors().builds());
  for (std::size_t i = 0; i < a.particles().size(); ++i) {
    ASSERT_EQ(a.particles().x[i].x, b.particles().x[i].x) << i;
    ASSERT_EQ(a.particles().x[i].z, b.particles().x[i].z) << i;
  }
}

// A checkpoint carries the rebuild rule its run began with: a run without the flight group
// (or one started before it existed) goes on without it, whatever the scene now says.
TEST(FlightGroup, ARunContinuesWithTheRebuildRuleItBeganWith) {
  World a = bed_and_cloud(false, 40, 14.0, {});
  for (int s = 0; s < 1200; ++s) a.step();
  hscell::BinaryWriter out;
  a.save(out);
  World b = bed_and_cloud(true, 0, 14.0, {});
  hscell::BinaryReader in(out.bytes(), "memory");
  b.load(in);
  EXPECT_FALSE(b.config().flight_group);
  for (int s = 0; s < 2500; ++s) a.step(), b.step();
  EXPECT_EQ(a.neighbors().builds(), b.neighbors().builds());
  for (std::size_t i = 0; i < a.particles().size(); ++i) ASSERT_EQ(a.particles().x[i].z, b.particles().x[i].z) << i;
}

// A checkpoint of version 4 (before the flight group: the World's image without the rule's
// byte) goes on without the group, whatever the scene says.
TEST(FlightGroup, AVersion4CheckpointGoesOnWithoutTheGroup) {
  World a = bed_and_cloud(false, 40, 14.0, {});
  for (int s = 0; s < 1200; ++s) a.step();
  hscell::BinaryWriter out;
  a.save(out);
  std::string v4 = out.bytes();
  v4.pop_back();
  World b = bed_and_cloud(true, 0, 14.0, {});
  hscell::BinaryReader in(v4, "memory");
  b.load(in, true, false);
  EXPECT_TRUE(in.at_end());
  EXPECT_FALSE(b.config().flight_group);
  for (int s = 0; s < 2500; ++s) a.step(), b.step();
  for (std::size_t i = 0; i < a.particles().size(); ++i) ASSERT_EQ(a.particles().x[i].z, b.particles().x[i].z) << i;
}
